<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <obstacle_in_cell_18/>
        <shoot/>
        <ReactiveFallback>
          <obstacle_in_cell_8/>
          <idle/>
        </ReactiveFallback>
      </ReactiveSequence>
      <ReactiveSequence>
        <ReactiveFallback>
          <enemy_ahead/>
          <obstacle_in_cell_8/>
          <wall_ahead/>
          <ReactiveSequence>
            <Inverter>
              <ReactiveFallback>
                <obstacle_in_cell_18/>
                <path_clear/>
              </ReactiveFallback>
            </Inverter>
            <Inverter>
              <path_clear/>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
        <jump_right/>
      </ReactiveSequence>
      <move_right/>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="enemy_ahead"/>
    <Action ID="idle"/>
    <Action ID="jump_right"/>
    <Action ID="move_right"/>
    <Condition ID="obstacle_in_cell_18"/>
    <Condition ID="obstacle_in_cell_8"/>
    <Condition ID="path_clear"/>
    <Action ID="shoot"/>
    <Condition ID="wall_ahead"/>
  </TreeNodesModel>
</root>
