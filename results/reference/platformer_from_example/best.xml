<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <on_ground/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <ReactiveFallback>
          <wall_ahead/>
          <Inverter>
            <obstacle_in_cell_18/>
          </Inverter>
        </ReactiveFallback>
        <jump_right/>
      </ReactiveSequence>
      <move_right/>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_18"/>
    <Condition ID="on_ground"/>
    <Action ID="shoot"/>
    <Condition ID="wall_ahead"/>
  </TreeNodesModel>
</root>
