<?xml version="1.0"?>
<!-- Bad tree 1 of obtea check's robot fixtures: the five actions that bring a coffee to Table2
     in one ReactiveSequence. With actions done in the tick that starts them it reaches the goal
     in one tick; on a robot, where Make(Coffee) takes time, the next tick re-ticks the finished
     Make(Coffee) (the coffee exists now, so it cannot run) and halts MoveTo(Coffee). -->
<root BTCPP_format="4" main_tree_to_execute="BringCoffee">
  <BehaviorTree ID="BringCoffee">
    <ReactiveSequence>
      <Make x="Coffee"/>
      <MoveTo x="Coffee"/>
      <PickUp o="Coffee"/>
      <MoveTo x="Table2"/>
      <PutDown o="Coffee" p="Table2"/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
