<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <Inverter>
          <path_clear/>
        </Inverter>
        <jump/>
      </ReactiveSequence>
      <ReactiveSequence>
        <obstacle_in_cell_8/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <pit_ahead/>
        </Inverter>
        <move_right/>
      </ReactiveSequence>
      <run_right/>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="jump"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="path_clear"/>
    <Condition ID="pit_ahead"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
