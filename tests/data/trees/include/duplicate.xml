<root BTCPP_format="4" main_tree_to_execute="main">
  <include path="common/rest.xml"/>
  <BehaviorTree ID="main">
    <SubTree ID="rest"/>
  </BehaviorTree>
  <BehaviorTree ID="rest">
    <scripted label="mine"/>
  </BehaviorTree>
</root>
