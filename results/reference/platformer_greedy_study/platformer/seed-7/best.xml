<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <Inverter>
          <obstacle_in_cell_6/>
        </Inverter>
        <jump_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <run_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <enemy_ahead/>
        <enemy_ahead/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Inverter>
            <enemy_in_cell_7/>
          </Inverter>
          <Inverter>
            <enemy_ahead/>
          </Inverter>
          <shoot/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_ahead"/>
    <Condition ID="enemy_in_cell_7"/>
    <Action ID="jump_right"/>
    <Condition ID="obstacle_in_cell_6"/>
    <Condition ID="path_clear"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
