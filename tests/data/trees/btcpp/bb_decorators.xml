<?xml version="1.0" encoding="UTF-8"?>
<!-- Delay and Timeout in milliseconds (frames of the simulator's clock: 100 ms = 3 frames at
     1/30 s), Precondition, and Repeat and RetryUntilSuccessful counting from the blackboard. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
        <Sequence>
            <Script code="cycles := 3; attempts := 2; go := true"/>
            <Delay delay_msec="100">
                <scripted label="late" frames="0"/>
            </Delay>
            <Repeat num_cycles="{cycles}">
                <scripted label="again" frames="0"/>
            </Repeat>
            <ForceSuccess>
                <RetryUntilSuccessful num_attempts="{attempts}">
                    <scripted label="fails" frames="0" outcome="failure"/>
                </RetryUntilSuccessful>
            </ForceSuccess>
            <Precondition if="go" else="FAILURE">
                <scripted label="guarded"/>
            </Precondition>
            <Precondition if="!go" else="SUCCESS">
                <scripted label="never"/>
            </Precondition>
            <ForceSuccess>
                <Timeout msec="100">
                    <scripted label="slow" frames="10"/>
                </Timeout>
            </ForceSuccess>
            <Timeout msec="1000">
                <scripted label="quick" frames="2"/>
            </Timeout>
        </Sequence>
    </BehaviorTree>
    <TreeNodesModel>
        <Action ID="scripted">
            <input_port name="frames" type="double">ticks before it ends</input_port>
            <input_port name="label" type="std::string">a name for the log</input_port>
            <input_port name="outcome" type="std::string">success or failure</input_port>
        </Action>
    </TreeNodesModel>
</root>
