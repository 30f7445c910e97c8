<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <Inverter>
          <on_ground/>
        </Inverter>
        <Inverter>
          <obstacle_in_cell_6/>
        </Inverter>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <run_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <obstacle_in_cell_7/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Inverter>
            <pit_ahead/>
          </Inverter>
          <jump/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="jump"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_6"/>
    <Condition ID="obstacle_in_cell_7"/>
    <Condition ID="on_ground"/>
    <Condition ID="path_clear"/>
    <Condition ID="pit_ahead"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
