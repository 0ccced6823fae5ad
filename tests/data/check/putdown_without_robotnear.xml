<?xml version="1.0"?>
<!-- Bad tree 2: brings a coffee to Table2 the way obtea's contract form does, but the check
     RobotNear(Table2) before PutDown(Coffee,Table2) was left out. The simulated robot refuses
     the PutDown away from Table2 and the fallback moves on, so the goal is reached; a real
     robot would put the coffee down wherever it stands. -->
<root BTCPP_format="4" main_tree_to_execute="BringCoffee">
  <BehaviorTree ID="BringCoffee">
    <ReactiveFallback>
      <On o="Coffee" p="Table2"/>
      <ReactiveSequence>
        <Holding o="Coffee"/>
        <ReactiveFallback>
          <KeepRunningUntilFailure>
            <PutDown o="Coffee" p="Table2"/>
          </KeepRunningUntilFailure>
          <KeepRunningUntilFailure>
            <MoveTo x="Table2"/>
          </KeepRunningUntilFailure>
        </ReactiveFallback>
      </ReactiveSequence>
      <ReactiveSequence>
        <Holding o="Nothing"/>
        <RobotNear x="Coffee"/>
        <KeepRunningUntilFailure>
          <PickUp o="Coffee"/>
        </KeepRunningUntilFailure>
      </ReactiveSequence>
      <ReactiveSequence>
        <Exists o="Coffee"/>
        <KeepRunningUntilFailure>
          <MoveTo x="Coffee"/>
        </KeepRunningUntilFailure>
      </ReactiveSequence>
      <KeepRunningUntilFailure>
        <Make x="Coffee"/>
      </KeepRunningUntilFailure>
    </ReactiveFallback>
  </BehaviorTree>
</root>
