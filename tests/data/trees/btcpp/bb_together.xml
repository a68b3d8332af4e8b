<?xml version="1.0" encoding="UTF-8"?>
<!-- Everything together: a Repeat counting from the blackboard over a remapped SubTree whose
     Retry gets past a failing ScriptCondition, a counter written back through the remapping,
     and a last step guarded by _skipIf that marks the end with _onSuccess. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
        <Sequence>
            <Script code="objects := 2; done := 0; label := 'item'"/>
            <Repeat num_cycles="{objects}">
                <SubTree ID="Fetch" what="{label}" count="{done}"/>
            </Repeat>
            <ScriptCondition code="done == objects"/>
            <scripted label="last" _skipIf="done &lt; objects" _onSuccess="finished := true"/>
        </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Fetch">
        <Sequence>
            <Script code="attempt := 0"/>
            <RetryUntilSuccessful num_attempts="3">
                <Sequence>
                    <Script code="attempt += 1"/>
                    <ScriptCondition code="attempt &gt; 1"/>
                    <scripted label="{what}" frames="1"/>
                </Sequence>
            </RetryUntilSuccessful>
            <Script code="count += 1"/>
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
