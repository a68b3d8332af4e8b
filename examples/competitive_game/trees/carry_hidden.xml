<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="carry_hidden">
    <BehaviorTree ID="carry_hidden">
        <Sequence name="carry the cylinder behind the back from the repository to the goal">
            <Action ID="grab" hand="right" object="cylinder"/>
            <Action ID="posture" hand="right" posture="behind"/>
            <Action ID="navigate" region="robot_goal"/>
            <Action ID="posture" hand="right" posture="front"/>
            <Action ID="place" object="cylinder" region="robot_goal"/>
        </Sequence>
    </BehaviorTree>
</root>
