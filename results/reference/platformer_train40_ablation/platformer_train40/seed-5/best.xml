<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <Inverter>
          <pit_ahead/>
        </Inverter>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <path_clear/>
        <move_right/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <path_clear/>
        </Inverter>
        <jump/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Inverter>
            <pit_ahead/>
          </Inverter>
          <move_left/>
        </ReactiveSequence>
        <run_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="jump"/>
    <Action ID="move_left"/>
    <Action ID="move_right"/>
    <Condition ID="path_clear"/>
    <Condition ID="pit_ahead"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
