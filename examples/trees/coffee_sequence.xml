<?xml version="1.0"?>
<!-- Written by hand, as LLM-to-BT systems write trees: a fixed sequence of actions whose ports
     are named freely (target, object, place). Brings a coffee to Table1. -->
<root BTCPP_format="4" main_tree_to_execute="BringCoffee">
  <BehaviorTree ID="BringCoffee">
    <Fallback>
      <Condition ID="On" arg0="Coffee" arg1="Table1"/>
      <Sequence>
        <Action ID="MoveTo" target="CoffeeStation"/>
        <Action ID="MakeCoffee"/>
        <Action ID="PickUp" object="Coffee"/>
        <Action ID="MoveTo" target="Table1"/>
        <Action ID="PutDown" object="Coffee" place="Table1"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
