<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <obstacle_in_cell_7/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <obstacle_in_cell_5/>
        </Inverter>
        <jump/>
      </ReactiveSequence>
      <jump_right/>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="jump"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_5"/>
    <Condition ID="obstacle_in_cell_7"/>
    <Condition ID="path_clear"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
