<?xml version="1.0"?>
<!-- Bad tree 3: a fixed plan that brings a coffee to Table2 after a needless trip to Table1
     first. It reaches the goal, whatever an action takes, at more than the optimal cost. -->
<root BTCPP_format="4" main_tree_to_execute="BringCoffee">
  <BehaviorTree ID="BringCoffee">
    <Fallback>
      <On o="Coffee" p="Table2"/>
      <Sequence>
        <MoveTo x="Table1"/>
        <Make x="Coffee"/>
        <MoveTo x="Coffee"/>
        <PickUp o="Coffee"/>
        <MoveTo x="Table2"/>
        <PutDown o="Coffee" p="Table2"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
