<?xml version='1.0' encoding='UTF-8'?>
<!-- PlotJuggler layout for a wfm_ros replay bag (one muscle, named "muscle"): forces,
     length and activation from the sensor_msgs/JointState topics, on the samples'
     header stamps. Load the bag's .mcap, then this layout (File > Load layout). -->
<root>
 <tabbed_widget parent="main_window" name="Main Window">
  <Tab containers="1" tab_name="muscle">
   <Container>
    <DockSplitter orientation="-" sizes="0.5;0.25;0.25" count="3">
     <DockArea name="forces [N]">
      <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
       <range left="0" right="1" top="1" bottom="0"/>
       <limitY/>
       <curve name="/muscle_states/muscle/effort" color="#1f77b4"/>
       <curve name="/muscle_forces/muscle/titin/effort" color="#d62728"/>
       <curve name="/muscle_forces/muscle/ce/effort" color="#2ca02c"/>
      </plot>
     </DockArea>
     <DockArea name="musculotendon length [m]">
      <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
       <range left="0" right="1" top="1" bottom="0"/>
       <limitY/>
       <curve name="/muscle_states/muscle/position" color="#9467bd"/>
      </plot>
     </DockArea>
     <DockArea name="activation [1]">
      <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
       <range left="0" right="1" top="1" bottom="0"/>
       <limitY/>
       <curve name="/muscle_activation/muscle/position" color="#ff7f0e"/>
      </plot>
     </DockArea>
    </DockSplitter>
   </Container>
  </Tab>
  <currentTabIndex index="0"/>
 </tabbed_widget>
 <use_relative_time_offset enabled="1"/>
 <Plugins>
  <plugin ID="DataLoad MCAP">
   <parameters use_timestamp="1" clamp_large_arrays="0" max_array_size="500" selected_topics=""/>
  </plugin>
 </Plugins>
 <customMathEquations/>
 <snippets/>
</root>
