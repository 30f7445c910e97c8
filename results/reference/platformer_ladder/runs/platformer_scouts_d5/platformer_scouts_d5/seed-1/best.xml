<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <obstacle_in_cell_8/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <enemy_in_cell_3/>
        </Inverter>
        <Inverter>
          <path_clear/>
        </Inverter>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Inverter>
            <path_clear/>
          </Inverter>
          <jump/>
        </ReactiveSequence>
        <run_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_in_cell_3"/>
    <Action ID="jump"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="path_clear"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
