<?xml version="1.0" encoding="UTF-8" ?>
<!-- The set-up of configs/dam_break_3d.json for DualSPHysics 5.4 (docs/peers.md, "3-D dam break"):
     a 0.1 x 0.1 x 0.2 m water column at the left of a 0.5 x 0.1 x 0.3 m tank. Every wall is a
     plane of dynamic boundary particles; the generator lays the lattice on multiples of dp and
     lets the tank's planes (x = 0, y = 0, z = 0 and the far ones dp further than the tank's size)
     take the column's first layer, so the water's centres lie at dp .. 0.1 (x, y) and dp .. 0.2 (z):
     the wcmps layout (dp/2 .. L - dp/2 from the wall) moved by dp/2 on every axis, each wall
     half a spacing outside its plane. scripts/peer_dam_break.py takes the dp/2 back off.
     ViscoBoundFactor 0: no viscous coupling with the walls, which are free-slip in the wcmps
     scene. c0 = 35 m/s as there. run_dam_break_3d.sh writes DP, the tank's sizes and TMAX into a
     copy of this file. -->
<case>
  <casedef>
    <constantsdef>
      <gravity x="0" y="0" z="-9.81" />
      <rhop0 value="1000" />
      <rhopgradient value="2" />
      <hswl value="0" auto="true" />
      <gamma value="7" />
      <speedsystem value="0" auto="true" />
      <coefsound value="20" />
      <speedsound value="35" auto="false" />
      <coefh value="1.0" />
      <cflnumber value="0.2" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9" />
    <geometry>
      <definition dp="@DP@">
        <pointmin x="-0.05" y="-0.05" z="-0.05" />
        <pointmax x="0.55" y="0.15" z="0.35" />
      </definition>
      <commands>
        <mainlist>
          <setdrawmode mode="full" />
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="0" />
            <size x="0.1" y="0.1" z="0.2" />
          </drawbox>
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>bottom | left | right | front | back</boxfill>
            <point x="0" y="0" z="0" />
            <size x="@LX@" y="@LY@" z="@LZ@" />
          </drawbox>
        </mainlist>
      </commands>
    </geometry>
  </casedef>
  <execution>
    <parameters>
      <parameter key="SavePosDouble" value="0" />
      <parameter key="StepAlgorithm" value="2" />
      <parameter key="Kernel" value="2" />
      <parameter key="ViscoTreatment" value="1" />
      <parameter key="Visco" value="0.01" />
      <parameter key="ViscoBoundFactor" value="0" />
      <parameter key="DensityDT" value="2" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="0" />
      <parameter key="RigidAlgorithm" value="1" />
      <parameter key="CoefDtMin" value="0.05" />
      <parameter key="DtIni" value="0" />
      <parameter key="DtMin" value="0" />
      <parameter key="DtFixed" value="0" />
      <parameter key="DtAllParticles" value="0" />
      <parameter key="TimeMax" value="@TMAX@" />
      <parameter key="TimeOut" value="0.004" />
      <parameter key="PartsOutMax" value="1" />
      <parameter key="RhopOutMin" value="700" />
      <parameter key="RhopOutMax" value="1300" />
      <simulationdomain>
        <posmin x="default" y="default" z="default" />
        <posmax x="default" y="default" z="default + 50%" />
      </simulationdomain>
    </parameters>
  </execution>
</case>
