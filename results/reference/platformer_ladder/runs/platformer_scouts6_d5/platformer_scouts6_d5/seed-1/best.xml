<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <on_ground/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <jump_lands_safe/>
        </Inverter>
        <obstacle_in_cell_7/>
        <move_right/>
      </ReactiveSequence>
      <jump_right/>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="jump_lands_safe"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_7"/>
    <Condition ID="on_ground"/>
    <Condition ID="path_clear"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
