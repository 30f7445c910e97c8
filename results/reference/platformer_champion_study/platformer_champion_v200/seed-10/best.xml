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
        <Inverter>
          <obstacle_in_cell_2/>
        </Inverter>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <obstacle_in_cell_5/>
        <jump/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <obstacle_in_cell_8/>
          <Inverter>
            <enemy_in_cell_5/>
          </Inverter>
          <Inverter>
            <jump_lands_safe/>
          </Inverter>
          <move_right/>
        </ReactiveSequence>
        <ReactiveSequence>
          <obstacle_in_cell_2/>
          <move_left/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_in_cell_5"/>
    <Action ID="jump"/>
    <Condition ID="jump_lands_safe"/>
    <Action ID="jump_right"/>
    <Action ID="move_left"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_2"/>
    <Condition ID="obstacle_in_cell_5"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="on_ground"/>
    <Condition ID="path_clear"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
