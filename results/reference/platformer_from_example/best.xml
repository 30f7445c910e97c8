<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <ReactiveFallback>
          <obstacle_in_cell_18/>
          <enemy_in_cell_7/>
          <jump_right/>
          <shoot/>
        </ReactiveFallback>
        <shoot/>
      </ReactiveSequence>
      <obstacle_in_cell_1/>
      <ReactiveSequence>
        <wall_ahead/>
        <jump_right/>
      </ReactiveSequence>
      <move_right/>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_in_cell_7"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_1"/>
    <Condition ID="obstacle_in_cell_18"/>
    <Action ID="shoot"/>
    <Condition ID="wall_ahead"/>
  </TreeNodesModel>
</root>
