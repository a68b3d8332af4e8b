<?xml version="1.0" encoding="UTF-8"?>
<!-- Blackboard ports: a Script writes keys that actions read as {key}; SetBlackboard copies a
     key and writes a literal. Two scripted actions: frames 2 and 3, both labelled "first". -->
<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
        <Sequence>
            <Script code="steps := 2; who := 'first'"/>
            <scripted frames="{steps}" label="{who}"/>
            <SetBlackboard value="{who}" output_key="copy"/>
            <SetBlackboard value="3" output_key="more"/>
            <scripted frames="{more}" label="{copy}"/>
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
