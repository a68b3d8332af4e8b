<?xml version="1.0" encoding="UTF-8"?>
<!-- An ordinary BehaviorTree.CPP file: no BTCPP_format, a port default from the model,
     nodes with fixed answers. Succeeds after the scripted action's 2 frames. -->
<root main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
        <Sequence>
            <ForceSuccess>
                <scripted outcome="failure"/>
            </ForceSuccess>
            <SubTree ID="Walk" name="walk a little"/>
            <AlwaysSuccess/>
        </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Walk">
        <Inverter>
            <ForceFailure>
                <scripted label="walk"/>
            </ForceFailure>
        </Inverter>
    </BehaviorTree>
    <TreeNodesModel>
        <Action ID="scripted">
            <input_port name="frames" type="double" default="2">ticks before it ends</input_port>
            <input_port name="label" type="std::string"/>
            <input_port name="outcome" type="std::string" default="success"/>
            <MetadataFields>
                <Metadata author="tests"/>
            </MetadataFields>
        </Action>
    </TreeNodesModel>
</root>
