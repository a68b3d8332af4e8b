<?xml version="1.0" encoding="UTF-8"?>
<!-- Pre- and post-conditions: _skipIf, _successIf and _failureIf decide without ticking the
     node; _onSuccess / _onFailure, then _post, run after it; _while halts a running node when it
     turns false, and _onHalted runs then. The log key ends as 'SFAH'. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
        <Sequence>
            <Script code="door := 'closed'; tries := 0; log := ''"/>
            <scripted label="skipped" _skipIf="door == 'closed'"/>
            <scripted label="forced" _successIf="door == 'closed'" _onSuccess="log := log .. 'S'"/>
            <ForceSuccess>
                <scripted label="refused" _failureIf="tries == 0" _onFailure="log := log .. 'F'" _post="tries += 1"/>
            </ForceSuccess>
            <scripted label="after" frames="1" _onSuccess="log := log .. 'A'" _post="tries += 1"/>
            <Parallel success_count="1" failure_count="2">
                <scripted label="long" frames="10" _while="tries &lt; 4" _onHalted="log := log .. 'H'"/>
                <KeepRunningUntilFailure>
                    <Script code="tries += 1"/>
                </KeepRunningUntilFailure>
            </Parallel>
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
