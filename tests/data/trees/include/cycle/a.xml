<root BTCPP_format="4" main_tree_to_execute="a">
  <include path="b.xml"/>
  <BehaviorTree ID="a">
    <SubTree ID="b"/>
  </BehaviorTree>
</root>
