<root BTCPP_format="4" main_tree_to_execute="main">
  <include ros_pkg="my_trees" path="trees/rest.xml"/>
  <BehaviorTree ID="main">
    <SubTree ID="rest"/>
  </BehaviorTree>
</root>
