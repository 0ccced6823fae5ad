<?xml version="1.0"?>
<!-- Bad tree 5: a correct tree whose two SubTree instances in MainTree have the same name, so
     both get the path "On(Coffee,Table2)". BehaviorTree.CPP 4.8.4 and later refuse to load it
     ("Duplicate SubTree path detected"); Groot2 cannot tell the two apart. -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Fallback>
      <SubTree ID="Done" name="On(Coffee,Table2)"/>
      <SubTree ID="Deliver" name="On(Coffee,Table2)"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="Done">
    <On o="Coffee" p="Table2"/>
  </BehaviorTree>
  <BehaviorTree ID="Deliver">
    <Sequence>
      <Make x="Coffee"/>
      <MoveTo x="Coffee"/>
      <PickUp o="Coffee"/>
      <MoveTo x="Table2"/>
      <PutDown o="Coffee" p="Table2"/>
    </Sequence>
  </BehaviorTree>
</root>
