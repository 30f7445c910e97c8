<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <Inverter>
          <obstacle_in_cell_2/>
        </Inverter>
        <obstacle_in_cell_7/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <obstacle_in_cell_5/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <enemy_in_cell_8/>
        <move_left/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <path_clear/>
          <Inverter>
            <obstacle_in_cell_0/>
          </Inverter>
          <move_right/>
        </ReactiveSequence>
        <ReactiveSequence>
          <Inverter>
            <jump_lands_safe/>
          </Inverter>
          <Inverter>
            <enemy_ahead/>
          </Inverter>
          <obstacle_in_cell_8/>
          <move_right/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_ahead"/>
    <Condition ID="enemy_in_cell_8"/>
    <Condition ID="jump_lands_safe"/>
    <Action ID="jump_right"/>
    <Action ID="move_left"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_0"/>
    <Condition ID="obstacle_in_cell_2"/>
    <Condition ID="obstacle_in_cell_5"/>
    <Condition ID="obstacle_in_cell_7"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="path_clear"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
