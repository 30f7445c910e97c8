<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <obstacle_in_cell_8/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <enemy_ahead/>
        </Inverter>
        <jump/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <pit_ahead/>
          <jump_right/>
        </ReactiveSequence>
        <idle/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_ahead"/>
    <Action ID="idle"/>
    <Action ID="jump"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="path_clear"/>
    <Condition ID="pit_ahead"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
