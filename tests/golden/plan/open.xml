<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="plan_open">
    <BehaviorTree ID="plan_open">
        <Sequence>
            <grab hand="right" object="cylinder" seed="1"/>
            <navigate region="robot_goal" seed="1"/>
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
    </TreeNodesModel>
</root>
