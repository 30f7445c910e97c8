<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence>
      <ReactiveSequence>
        <can_shoot/>
        <jump_right/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <shoot/>
        <ReactiveSequence>
          <can_shoot/>
          <enemy_ahead/>
          <shoot/>
          <move_left/>
        </ReactiveSequence>
        <shoot/>
      </ReactiveSequence>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="can_shoot"/>
    <Condition ID="enemy_ahead"/>
    <Action ID="jump_right"/>
    <Action ID="move_left"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
