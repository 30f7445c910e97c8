<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <on_ground/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <jump_lands_safe/>
        <jump_right/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <obstacle_in_cell_8/>
          <run_right/>
        </ReactiveSequence>
        <idle/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="idle"/>
    <Condition ID="jump_lands_safe"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="on_ground"/>
    <Condition ID="path_clear"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
