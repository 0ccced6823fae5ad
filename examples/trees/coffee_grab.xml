<?xml version="1.0"?>
<!-- Written by hand: uses an action the domain does not have (Grab, instead of PickUp) and
     checks a condition on a place the domain does not know (Table7). -->
<root BTCPP_format="4" main_tree_to_execute="BringCoffee">
  <BehaviorTree ID="BringCoffee">
    <Fallback>
      <Condition ID="On" arg0="Coffee" arg1="Table7"/>
      <Sequence>
        <Action ID="MoveTo" target="CoffeeStation"/>
        <Action ID="MakeCoffee"/>
        <Action ID="Grab" object="Coffee"/>
        <Action ID="MoveTo" target="Table1"/>
        <Action ID="PutDown" object="Coffee" place="Table1"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
