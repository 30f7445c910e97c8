<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <enemy_in_cell_8/>
        <move_left/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <obstacle_in_cell_7/>
        </Inverter>
        <Inverter>
          <obstacle_in_cell_2/>
        </Inverter>
        <jump_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <run_right/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Inverter>
            <obstacle_in_cell_2/>
          </Inverter>
          <shoot/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_in_cell_8"/>
    <Action ID="jump_right"/>
    <Action ID="move_left"/>
    <Condition ID="obstacle_in_cell_2"/>
    <Condition ID="obstacle_in_cell_7"/>
    <Condition ID="path_clear"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
