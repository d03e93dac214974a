<!-- The G1 model on a flat plane with the environment's physics step (0.005 s). The plane uses
     the terrain's collision bits (contype=1 conaffinity=1) and geom group 0, as the scene
     builder's terrain does. -->
<mujoco model="g1_plane">
  <include file="../../assets/g1/g1.xml"/>
  <option timestep="0.005"/>
  <worldbody>
    <geom name="terrain" type="plane" size="10 10 0.1" contype="1" conaffinity="1" group="0"/>
  </worldbody>
</mujoco>
