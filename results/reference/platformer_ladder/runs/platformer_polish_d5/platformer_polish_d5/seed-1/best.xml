<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <Inverter>
          <enemy_in_cell_3/>
        </Inverter>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <path_clear/>
        </Inverter>
        <jump/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <enemy_ahead/>
          <idle/>
        </ReactiveSequence>
        <ReactiveSequence>
          <jump_lands_safe/>
          <run_right/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_ahead"/>
    <Condition ID="enemy_in_cell_3"/>
    <Action ID="idle"/>
    <Action ID="jump"/>
    <Condition ID="jump_lands_safe"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="path_clear"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
