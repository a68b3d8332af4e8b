<?xml version="1.0" encoding="UTF-8"?>
<!-- Every flow node together; runs to success in a few frames. -->
<root BTCPP_format="4" main_tree_to_execute="Flow">
    <BehaviorTree ID="Flow">
        <SequenceWithMemory>
            <ReactiveFallback>
                <AlwaysFailure/>
                <scripted frames="1" label="fallback"/>
            </ReactiveFallback>
            <IfThenElse>
                <AlwaysSuccess/>
                <Repeat num_cycles="2">
                    <scripted frames="1" label="twice"/>
                </Repeat>
                <AlwaysFailure/>
            </IfThenElse>
            <WhileDoElse>
                <AlwaysFailure/>
                <KeepRunningUntilFailure>
                    <AlwaysSuccess/>
                </KeepRunningUntilFailure>
                <scripted label="else"/>
            </WhileDoElse>
        </SequenceWithMemory>
    </BehaviorTree>
</root>
