<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <Inverter>
          <jump_lands_safe/>
        </Inverter>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <obstacle_in_cell_2/>
        </Inverter>
        <shoot/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <on_ground/>
          <jump/>
        </ReactiveSequence>
        <ReactiveSequence>
          <Inverter>
            <enemy_in_cell_7/>
          </Inverter>
          <enemy_in_cell_4/>
          <jump/>
        </ReactiveSequence>
        <run_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_in_cell_4"/>
    <Condition ID="enemy_in_cell_7"/>
    <Action ID="jump"/>
    <Condition ID="jump_lands_safe"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_2"/>
    <Condition ID="on_ground"/>
    <Condition ID="path_clear"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
