<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <pit_ahead/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <obstacle_in_cell_8/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <on_ground/>
          <Inverter>
            <enemy_in_cell_8/>
          </Inverter>
          <jump_right/>
        </ReactiveSequence>
        <ReactiveSequence>
          <Inverter>
            <obstacle_in_cell_3/>
          </Inverter>
          <run_right/>
        </ReactiveSequence>
        <move_left/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_in_cell_8"/>
    <Action ID="jump_right"/>
    <Action ID="move_left"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_3"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="on_ground"/>
    <Condition ID="path_clear"/>
    <Condition ID="pit_ahead"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
