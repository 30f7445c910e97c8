<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <on_ground/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <jump_lands_safe/>
        </Inverter>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <obstacle_in_cell_5/>
          <jump/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="jump"/>
    <Condition ID="jump_lands_safe"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_5"/>
    <Condition ID="on_ground"/>
    <Condition ID="path_clear"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
