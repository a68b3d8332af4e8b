<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="carry_hidden">
    <BehaviorTree ID="carry_hidden">
        <Sequence name="carry the cylinder hidden">
            <grab hand="left" object="cylinder"/>
            <ReactiveSequence>
                <Clause clause="human not-sees robot carries cylinder"/>
                <scripted frames="30" label="walk"/>
            </ReactiveSequence>
            <Fallback>
                <Inverter>
                    <Clause clause="cylinder in robot_goal"/>
                </Inverter>
                <RetryUntilSuccessful num_attempts="3">
                    <scripted label="place"/>
                </RetryUntilSuccessful>
            </Fallback>
            <Parallel success_count="-1" failure_count="1">
                <scripted frames="2.5" outcome="success"/>
                <Clause name="still hidden" clause="human not-sees cylinder"/>
            </Parallel>
            <ForceSuccess>
                <AlwaysFailure/>
            </ForceSuccess>
            <Inverter>
                <ForceFailure name="never">
                    <AlwaysSuccess/>
                </ForceFailure>
            </Inverter>
        </Sequence>
    </BehaviorTree>
    <TreeNodesModel>
        <Action ID="grab">
            <input_port name="hand" type="std::string">text</input_port>
            <input_port name="object" type="std::string">text</input_port>
        </Action>
        <Action ID="scripted">
            <input_port name="frames" type="std::string">text</input_port>
            <input_port name="label" type="std::string">text</input_port>
            <input_port name="outcome" type="std::string">text</input_port>
        </Action>
        <Condition ID="Clause">
            <input_port name="clause" type="std::string">a clause of the selfsim goal language</input_port>
        </Condition>
    </TreeNodesModel>
</root>
