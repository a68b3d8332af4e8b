<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="t">
    <BehaviorTree ID="t">
        <wave hand="left"/>
    </BehaviorTree>
    <TreeNodesModel>
        <Action ID="grab">
            <input_port name="hand" type="std::string">hand</input_port>
        </Action>
    </TreeNodesModel>
</root>
