<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <enemy_near/>
        <jump/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <enemy_in_cell_3/>
        <Inverter>
          <obstacle_in_cell_8/>
        </Inverter>
        <idle/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Inverter>
            <obstacle_in_cell_0/>
          </Inverter>
          <obstacle_in_cell_7/>
          <shoot/>
        </ReactiveSequence>
        <jump_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_in_cell_3"/>
    <Condition ID="enemy_near"/>
    <Action ID="idle"/>
    <Action ID="jump"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_0"/>
    <Condition ID="obstacle_in_cell_7"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="path_clear"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
