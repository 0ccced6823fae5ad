<?xml version="1.0"?>
<!-- Written by hand in py_trees 2.6's XML (py_trees.parsers.behaviour_tree_xml): a memory-less
     Selector that stops once the coffee is on Table1, a Sequence with memory, and a sub-tree. -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Selector memory="false">
      <On arg0="Coffee" arg1="Table1"/>
      <Sequence memory="true">
        <MoveTo target="CoffeeStation"/>
        <MakeCoffee/>
        <PickUp object="Coffee"/>
        <SubTree ID="Deliver" name="deliver"/>
      </Sequence>
    </Selector>
  </BehaviorTree>
  <BehaviorTree ID="Deliver">
    <Sequence memory="true">
      <MoveTo target="Table1"/>
      <PutDown object="Coffee" place="Table1"/>
    </Sequence>
  </BehaviorTree>
</root>
