<?xml version="1.0" encoding="UTF-8"?>
<!-- SubTree remapping: a port mapped to another key ({name}), to the same key ({=}), to a
     literal; the body writes its port `result`, which is the parent's `answer`; what the body
     writes to keys it does not remap (`inner`) stays in its own blackboard. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
        <Sequence>
            <Script code="name := 'outer'; frames := 1"/>
            <SubTree ID="Step" label="{name}" frames="{=}" outcome="success" result="{answer}"/>
            <ScriptCondition code="answer == 'done outer'"/>
        </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Step">
        <Sequence>
            <scripted label="{label}" frames="{frames}" outcome="{outcome}"/>
            <Script code="inner := 7; result := 'done ' .. label"/>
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
