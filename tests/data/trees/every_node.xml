<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="carry_hidden">
    <BehaviorTree ID="carry_hidden">
        <Sequence name="carry the cylinder hidden">
            <Action ID="grab" hand="left" object="cylinder"/>
            <ReactiveSequence>
                <Condition ID="Clause" clause="human not-sees robot carries cylinder"/>
                <Action ID="scripted" frames="30" label="walk"/>
            </ReactiveSequence>
            <Fallback>
                <Inverter>
                    <Condition ID="Clause" clause="cylinder in robot_goal"/>
                </Inverter>
                <RetryUntilSuccessful num_attempts="3">
                    <Action ID="scripted" label="place"/>
                </RetryUntilSuccessful>
            </Fallback>
            <Parallel success_count="-1" failure_count="1">
                <Action ID="scripted" frames="2.5" outcome="success"/>
                <Condition ID="Clause" name="still hidden" clause="human not-sees cylinder"/>
            </Parallel>
        </Sequence>
    </BehaviorTree>
</root>
