<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <enemy_in_cell_5/>
        <move_left/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <path_clear/>
        </Inverter>
        <jump_lands_safe/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <can_shoot/>
        <move_right/>
      </ReactiveSequence>
      <jump_right/>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="can_shoot"/>
    <Condition ID="enemy_in_cell_5"/>
    <Condition ID="jump_lands_safe"/>
    <Action ID="jump_right"/>
    <Action ID="move_left"/>
    <Action ID="move_right"/>
    <Condition ID="path_clear"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
