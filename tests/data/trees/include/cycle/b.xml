<root BTCPP_format="4">
  <include path="./a.xml"/>
  <BehaviorTree ID="b">
    <scripted/>
  </BehaviorTree>
</root>
