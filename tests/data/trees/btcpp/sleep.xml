<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="pause_then_look">
    <BehaviorTree ID="pause_then_look">
        <SequenceStar>
            <Sleep msec="1500"/>
            <Sleep name="short" msec="20"/>
            <Sleep msec="0"/>
            <look_at target="human"/>
        </SequenceStar>
    </BehaviorTree>
</root>
