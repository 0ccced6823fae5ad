<?xml version="1.0"?>
<!-- Written by hand: makes and carries the coffee to Table1 but never puts it down, so the
     tree returns SUCCESS while the goal On(Coffee,Table1) does not hold. -->
<root BTCPP_format="4" main_tree_to_execute="BringCoffee">
  <BehaviorTree ID="BringCoffee">
    <Sequence>
      <MoveTo target="CoffeeStation"/>
      <MakeCoffee/>
      <PickUp object="Coffee"/>
      <MoveTo target="Table1"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="MoveTo"><input_port name="target"/></Action>
    <Action ID="MakeCoffee"/>
    <Action ID="PickUp"><input_port name="object"/></Action>
  </TreeNodesModel>
</root>
