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
        <enemy_ahead/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <Inverter>
          <can_shoot/>
        </Inverter>
        <move_right/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Inverter>
            <jump_lands_safe/>
          </Inverter>
          <Inverter>
            <enemy_ahead/>
          </Inverter>
          <obstacle_in_cell_8/>
          <move_right/>
        </ReactiveSequence>
        <ReactiveSequence>
          <obstacle_in_cell_7/>
          <shoot/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="can_shoot"/>
    <Condition ID="enemy_ahead"/>
    <Condition ID="jump_lands_safe"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_7"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="path_clear"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
