<root BTCPP_format="4" main_tree_to_execute="main">
  <include path="common/rest.xml"/> <include path="nowhere/none.xml"/>
  <BehaviorTree ID="main">
    <SubTree ID="rest"/>
  </BehaviorTree>
</root>
