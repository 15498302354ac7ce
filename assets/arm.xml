<!--
  The pegaso arm: seven hinge joints of primitive geoms, base at the origin,
  z up, shoulder at the pallet's surface (z = 0). The generated world model
  (sim/mjcf.cpp) includes this file and defines the materials it names:
  arm_link, arm_ee.

  Chain (all zero: the arm points straight up):
    j1 yaw (z) | j2 shoulder pitch (y) | upper arm 0.52 m | j3 roll (z)
    j4 elbow pitch (y), the forearm offset 0.10 m along the elbow axis so
       that it folds beside the upper arm | forearm 0.50 m | j5 roll (z)
    j6 wrist pitch (y) | j7 tool roll (z) | grapple, 0.15 m from j6 to the tip.
  Site `ee`: the grapple's contact face; its z axis points out of the tool.

  Actuators: one position servo per joint (force = kp (ctrl - q)) with
  implicit joint damping; World::step adds gravity compensation. Tracking
  a reference q(t) without lag: ctrl = q + (damping / kp) dq/dt.
  Collisions: arm geoms (contype 2, conaffinity 1) touch payloads and the
  pallet, never each other.
-->
<mujoco model="pegaso-arm">
  <default>
    <default class="arm">
      <joint type="hinge" limited="true" armature="0.05"/>
      <geom contype="2" conaffinity="1" material="arm_link" density="800" condim="4"
            solref="0.01 1" solimp="0.95 0.99 0.001"/>
      <position ctrllimited="true" forcelimited="true"/>
      <default class="ee">
        <geom material="arm_ee"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base" childclass="arm">
      <geom name="pedestal" type="cylinder" fromto="0 0 -0.10 0 0 -0.05" size="0.08"/>
      <body name="link1" pos="0 0 -0.05">
        <joint name="j1" axis="0 0 1" range="-2.9 2.9" damping="130"/>
        <geom name="link1" type="cylinder" fromto="0 0 0 0 0 0.03" size="0.065"/>
        <body name="link2" pos="0 0 0.05">
          <joint name="j2" axis="0 1 0" range="-2.0 2.0" damping="180"/>
          <geom name="link2" type="capsule" fromto="0 0 0 0 0 0.26" size="0.05"/>
          <body name="link3" pos="0 0 0.26">
            <joint name="j3" axis="0 0 1" range="-2.9 2.9" damping="40"/>
            <geom name="link3" type="capsule" fromto="0 0 0 0 0 0.26" size="0.05"/>
            <body name="link4" pos="0 0 0.26">
              <joint name="j4" axis="0 1 0" range="-2.9 2.9" damping="40"/>
              <geom name="elbow" type="capsule" fromto="0 0 0 0 0.10 0" size="0.045"/>
              <geom name="link4" type="capsule" fromto="0 0.10 0 0 0.10 0.25" size="0.045"/>
              <body name="link5" pos="0 0.10 0.25">
                <joint name="j5" axis="0 0 1" range="-2.9 2.9" damping="5"/>
                <geom name="link5" type="capsule" fromto="0 0 0 0 0 0.25" size="0.04"/>
                <body name="link6" pos="0 0 0.25">
                  <joint name="j6" axis="0 1 0" range="-2.2 2.2" damping="5"/>
                  <geom name="link6" type="capsule" fromto="0 0 0 0 0 0.06" size="0.04"/>
                  <body name="link7" pos="0 0 0.06">
                    <joint name="j7" axis="0 0 1" range="-2.9 2.9" damping="5"/>
                    <geom name="flange" class="ee" type="cylinder" fromto="0 0 0 0 0 0.02" size="0.04"/>
                    <body name="gripper" pos="0 0 0.02">
                      <geom name="grapple" class="ee" type="cylinder" fromto="0 0 0 0 0 0.04" size="0.03"/>
                      <geom name="pad" class="ee" type="cylinder" fromto="0 0 0.04 0 0 0.07" size="0.036"/>
                      <site name="ee" pos="0 0 0.07" size="0.005" group="4"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="j1" class="arm" joint="j1" kp="2700" ctrlrange="-2.9 2.9" forcerange="-800 800"/>
    <position name="j2" class="arm" joint="j2" kp="3700" ctrlrange="-2.0 2.0" forcerange="-800 800"/>
    <position name="j3" class="arm" joint="j3" kp="800" ctrlrange="-2.9 2.9" forcerange="-400 400"/>
    <position name="j4" class="arm" joint="j4" kp="800" ctrlrange="-2.9 2.9" forcerange="-400 400"/>
    <position name="j5" class="arm" joint="j5" kp="90" ctrlrange="-2.9 2.9" forcerange="-120 120"/>
    <position name="j6" class="arm" joint="j6" kp="90" ctrlrange="-2.2 2.2" forcerange="-120 120"/>
    <position name="j7" class="arm" joint="j7" kp="90" ctrlrange="-2.9 2.9" forcerange="-120 120"/>
  </actuator>
</mujoco>
