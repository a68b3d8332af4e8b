<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="carry_hidden">
    <BehaviorTree ID="carry_hidden">
        <Sequence name="carry the cylinder behind the back from the repository to the goal (every motion bound to seed 1: with 4 of seeds 1 to 100 the arm motion of the place shows the cylinder between the occluders)">
            <Action ID="grab" hand="right" object="cylinder" seed="1"/>
            <Action ID="navigate" name="step back from the table" pose="-0.95 1.3 -90" seed="1"/>
            <Action ID="posture" hand="right" posture="behind" seed="1"/>
            <Action ID="navigate" name="past the goal, behind the right occluder" pose="1.9 1 -90" seed="1"/>
            <Action ID="posture" hand="right" posture="home" seed="1"/>
            <Action ID="navigate" name="to the goal" pose="1.3 0.9 -90" seed="1"/>
            <Action ID="place" object="cylinder" region="robot_goal" seed="1"/>
        </Sequence>
    </BehaviorTree>
</root>
