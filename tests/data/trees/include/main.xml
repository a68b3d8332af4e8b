<root BTCPP_format="4" main_tree_to_execute="main">
  <!-- parts/carry.xml includes ../common/rest.xml: relative to parts/, not to this folder -->
  <include path="parts/carry.xml"/>
  <BehaviorTree ID="main">
    <Sequence>
      <SubTree ID="carry"/>
      <SubTree ID="rest"/>
    </Sequence>
  </BehaviorTree>
</root>
