<?xml version="1.0" encoding="UTF-8"?>
<root main_tree_to_execute="t">
    <BehaviorTree ID="t">
        <grab hand="left"/>
    </BehaviorTree>
    <TreeNodesModel>
        <Action ID="grab">
            <input_port name="hand" type="std::string">hand</input_port>
        </Action>
    </TreeNodesModel>
</root>
