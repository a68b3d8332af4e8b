<root BTCPP_format="4">
  <BehaviorTree ID="rest">
    <scripted label="from the package"/>
  </BehaviorTree>
</root>
