<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <Inverter>
          <obstacle_in_cell_7/>
        </Inverter>
        <jump_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <jump_lands_safe/>
        </Inverter>
        <Inverter>
          <enemy_near/>
        </Inverter>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <run_right/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <enemy_ahead/>
          <shoot/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_ahead"/>
    <Condition ID="enemy_near"/>
    <Condition ID="jump_lands_safe"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_7"/>
    <Condition ID="path_clear"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
