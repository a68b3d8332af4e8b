<root BTCPP_format="4">
  <BehaviorTree ID="rest">
    <scripted label="rest"/>
  </BehaviorTree>
</root>
