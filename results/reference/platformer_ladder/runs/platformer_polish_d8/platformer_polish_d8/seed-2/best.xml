<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <ReactiveSequence>
        <path_clear/>
        <shoot/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <path_clear/>
        </Inverter>
        <jump/>
      </ReactiveSequence>
      <ReactiveSequence>
        <Inverter>
          <pit_ahead/>
        </Inverter>
        <Inverter>
          <enemy_ahead/>
        </Inverter>
        <move_right/>
      </ReactiveSequence>
      <ReactiveFallback>
        <ReactiveSequence>
          <Inverter>
            <pit_ahead/>
          </Inverter>
          <move_left/>
        </ReactiveSequence>
        <ReactiveSequence>
          <Inverter>
            <can_shoot/>
          </Inverter>
          <move_right/>
        </ReactiveSequence>
        <run_right/>
      </ReactiveFallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="can_shoot"/>
    <Condition ID="enemy_ahead"/>
    <Action ID="jump"/>
    <Action ID="move_left"/>
    <Action ID="move_right"/>
    <Condition ID="path_clear"/>
    <Condition ID="pit_ahead"/>
    <Action ID="run_right"/>
    <Action ID="shoot"/>
  </TreeNodesModel>
</root>
