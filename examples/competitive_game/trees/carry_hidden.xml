<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="carry_hidden">
    <BehaviorTree ID="carry_hidden">
        <Sequence name="carry the cylinder behind the back from the repository to the goal (every motion bound to seed 1: with 4 of seeds 1 to 100 the arm motion of the place shows the cylinder between the occluders)">
            <grab hand="right" object="cylinder" seed="1"/>
            <navigate name="step back from the table" pose="-0.95 1.3 -90" seed="1"/>
            <posture hand="right" posture="behind" seed="1"/>
            <navigate name="past the goal, behind the right occluder" pose="1.9 1 -90" seed="1"/>
            <posture hand="right" posture="home" seed="1"/>
            <navigate name="to the goal" pose="1.3 0.9 -90" seed="1"/>
            <place object="cylinder" region="robot_goal" seed="1"/>
        </Sequence>
    </BehaviorTree>
    <TreeNodesModel>
        <Action ID="grab">
            <input_port name="object" type="std::string">object: the object to take</input_port>
            <input_port name="hand" type="std::string">hand: the free hand to take it with</input_port>
            <input_port name="seed" type="unsigned long">seed, optional: the motion planner's seed for this motion (default: the simulation's)</input_port>
        </Action>
        <Action ID="navigate">
            <input_port name="region" type="std::string">region, optional: the region to go and stand beside</input_port>
            <input_port name="pose" type="std::string">pose, optional: a floor pose to go to: "X Y YAW_DEG"</input_port>
            <input_port name="seed" type="unsigned long">seed, optional: the motion planner's seed for this motion (default: the simulation's)</input_port>
        </Action>
        <Action ID="place">
            <input_port name="object" type="std::string">object: the held object to put down</input_port>
            <input_port name="region" type="std::string">region: the region to put it in</input_port>
            <input_port name="seed" type="unsigned long">seed, optional: the motion planner's seed for this motion (default: the simulation's)</input_port>
        </Action>
        <Action ID="posture">
            <input_port name="hand" type="std::string">hand: the hand whose arm moves</input_port>
            <input_port name="posture" type="std::string">posture: the named posture: front, side, behind, home, ...</input_port>
            <input_port name="seed" type="unsigned long">seed, optional: the motion planner's seed for this motion (default: the simulation's)</input_port>
        </Action>
    </TreeNodesModel>
</root>
