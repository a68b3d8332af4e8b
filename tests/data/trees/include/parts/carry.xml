<root BTCPP_format="4">
  <include path="../common/rest.xml"/>
  <BehaviorTree ID="carry">
    <Sequence>
      <scripted label="carry"/>
      <SubTree ID="rest"/>
    </Sequence>
  </BehaviorTree>
</root>
