<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <pit_ahead/>
        <Inverter>
          <jump_lands_safe/>
        </Inverter>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <enemy_ahead/>
        <Inverter>
          <enemy_in_cell_8/>
        </Inverter>
        <on_ground/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <path_clear/>
        </Inverter>
        <jump/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <jump_lands_safe/>
          <Inverter>
            <obstacle_in_cell_8/>
          </Inverter>
          <move_right/>
        </ReactiveSequence>
        <run_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_ahead"/>
    <Condition ID="enemy_in_cell_8"/>
    <Action ID="jump"/>
    <Condition ID="jump_lands_safe"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="on_ground"/>
    <Condition ID="path_clear"/>
    <Condition ID="pit_ahead"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
