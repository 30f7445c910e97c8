<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <Inverter>
          <obstacle_in_cell_7/>
        </Inverter>
        <pit_ahead/>
        <jump_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <obstacle_in_cell_7/>
        </Inverter>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <obstacle_in_cell_5/>
        </Inverter>
        <shoot/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <path_clear/>
          <move_right/>
        </ReactiveSequence>
        <ReactiveSequence>
          <Inverter>
            <jump_lands_safe/>
          </Inverter>
          <move_right/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="jump_lands_safe"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_5"/>
    <Condition ID="obstacle_in_cell_7"/>
    <Condition ID="path_clear"/>
    <Condition ID="pit_ahead"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
