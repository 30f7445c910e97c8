<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <on_ground/>
        <Inverter>
          <obstacle_in_cell_5/>
        </Inverter>
        <Inverter>
          <enemy_in_cell_5/>
        </Inverter>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <obstacle_in_cell_7/>
        <obstacle_in_cell_6/>
        <run_right/>
      </ReactiveSequence>
      <jump_right/>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_in_cell_5"/>
    <Action ID="jump_right"/>
    <Condition ID="obstacle_in_cell_5"/>
    <Condition ID="obstacle_in_cell_6"/>
    <Condition ID="obstacle_in_cell_7"/>
    <Condition ID="on_ground"/>
    <Condition ID="path_clear"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
