<?xml version="1.0" encoding="UTF-8"?>
<!-- _autoremap: the body reads and writes the parent's keys, except private ones (`_mine`);
     a SubTree without remapping has a blackboard of its own (`count := 100` stays there). -->
<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
        <Sequence>
            <Script code="count := 1; _mine := 10"/>
            <SubTree ID="Bump" _autoremap="true"/>
            <SubTree ID="Bump" _autoremap="true"/>
            <SubTree ID="Isolated"/>
        </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Bump">
        <Sequence>
            <Script code="count += 1; _mine := count * 2"/>
            <scripted frames="0" label="{_mine}"/>
        </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Isolated">
        <Script code="count := 100"/>
    </BehaviorTree>
    <TreeNodesModel>
        <Action ID="scripted">
            <input_port name="frames" type="double">ticks before it ends</input_port>
            <input_port name="label" type="std::string">a name for the log</input_port>
            <input_port name="outcome" type="std::string">success or failure</input_port>
        </Action>
    </TreeNodesModel>
</root>
