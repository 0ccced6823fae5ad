<?xml version="1.0"?>
<!-- Bad tree 4: the usual BehaviorTree.CPP idiom. A Script writes what to bring and where, the
     SubTree remaps those entries into its own blackboard, and the leaves read them as {item}
     and {place}: which atom or action a leaf stands for is known only while the tree runs. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="item := 'Coffee'; table := 'Table2'"/>
      <SubTree ID="Deliver" item="{item}" place="{table}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Deliver">
    <Fallback>
      <On o="{item}" p="{place}"/>
      <Sequence>
        <Make x="{item}"/>
        <MoveTo x="{item}"/>
        <PickUp o="{item}"/>
        <MoveTo x="{place}"/>
        <PutDown o="{item}" p="{place}"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
