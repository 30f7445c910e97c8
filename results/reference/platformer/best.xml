<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence>
      <ReactiveFallback>
        <ReactiveFallback>
          <obstacle_in_cell_22/>
          <obstacle_in_cell_10/>
          <ReactiveFallback>
            <obstacle_in_cell_9/>
            <obstacle_in_cell_20/>
            <run_right/>
          </ReactiveFallback>
        </ReactiveFallback>
        <obstacle_in_cell_2/>
      </ReactiveFallback>
      <jump_right/>
      <shoot/>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="jump_right"/>
    <Condition ID="obstacle_in_cell_10"/>
    <Condition ID="obstacle_in_cell_2"/>
    <Condition ID="obstacle_in_cell_20"/>
    <Condition ID="obstacle_in_cell_22"/>
    <Condition ID="obstacle_in_cell_9"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
