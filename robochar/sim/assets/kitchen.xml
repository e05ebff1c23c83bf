<!-- robochar kitchen: a 6-DoF arm with a two-finger gripper on a counter, the objects of the paper's scenarios.
     Units: metres, kilograms, radians. World z is up, the counter top is at z = 0.9, the arm base at the origin of the
     counter top, the person stands across the counter on +x, the doorway is on -y.
     Object bodies have their frame at the bottom centre; their names are the object names of data/action_space.yaml.
     Collision bits: world/objects contype 1, conaffinity 3; arm contype 2, conaffinity 1 (the arm never collides with
     itself); flower contype 4, conaffinity 2 (touches only the fingers). The grasp welds are added by robochar.sim.scene. -->
<mujoco model="robochar_kitchen">
  <compiler angle="radian" autolimits="true"/>
  <!-- sleep: resting objects are put to sleep (4x faster steps); contacts and the grasp welds wake them -->
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="5">
    <flag sleep="enable"/>
  </option>
  <size memory="20M"/>
  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
    <quality shadowsize="1024" offsamples="4"/>
    <global offwidth="1280" offheight="960"/>
  </visual>
  <statistic center="0.3 0 1.0" extent="1.6"/>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.92 0.94 0.97" rgb2="0.75 0.8 0.88" width="256" height="256"/>
    <texture name="tiles" type="2d" builtin="checker" rgb1="0.82 0.8 0.76" rgb2="0.72 0.7 0.66" width="256" height="256"/>
    <material name="floor" texture="tiles" texrepeat="8 8" rgba="0.8 0.78 0.75 1"/>
    <material name="counter" rgba="0.86 0.82 0.74 1"/>
    <material name="cabinetwood" rgba="0.62 0.45 0.3 1"/>
    <material name="arm" rgba="0.93 0.93 0.95 1" specular="0.4" shininess="0.6"/>
    <material name="joint" rgba="0.25 0.45 0.75 1" specular="0.4"/>
    <material name="finger" rgba="0.2 0.2 0.22 1"/>
    <material name="ceramic" rgba="0.96 0.96 0.93 1" specular="0.5"/>
    <material name="metal" rgba="0.62 0.64 0.68 1" specular="0.8" shininess="0.8"/>
    <material name="skin" rgba="0.93 0.76 0.65 1"/>
  </asset>

  <default>
    <default class="world">
      <geom contype="1" conaffinity="3" friction="0.8 0.01 0.001"/>
    </default>
    <default class="obj">
      <geom contype="1" conaffinity="3" friction="1.0 0.01 0.001" solref="0.01 1" condim="4"/>
    </default>
    <default class="deco">
      <geom contype="0" conaffinity="0" density="0" group="1"/>
    </default>
    <default class="arm">
      <geom contype="2" conaffinity="1" material="arm" group="1"/>
      <joint damping="2" armature="0.05"/>
      <position kp="2500" dampratio="1" forcerange="-300 300"/>
    </default>
    <default class="finger">
      <geom contype="2" conaffinity="1" material="finger" friction="1.5 0.02 0.002" condim="4" solref="0.01 1"/>
      <joint type="slide" damping="5" armature="0.01" range="0.004 0.09"/>
      <position kp="600" dampratio="1" forcerange="-40 40" ctrlrange="0.004 0.09"/>
    </default>
  </default>

  <worldbody>
    <light name="sun" pos="0.6 -1.2 3.2" dir="-0.2 0.4 -1" diffuse="0.6 0.6 0.6" castshadow="true"/>
    <light name="fill" pos="-1 1 2.5" dir="0.4 -0.3 -1" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="floor" class="world" type="plane" size="4 4 0.1" material="floor"/>
    <geom name="wall" class="deco" type="box" pos="-0.9 0 1.4" size="0.02 2.2 1.4" rgba="0.93 0.91 0.86 1"/>
    <geom name="counter_body" class="deco" type="box" pos="0.2 0 0.45" size="0.55 0.95 0.45" material="counter"/>
    <!-- the counter's collision surface: a plane at the top height (analytic contacts; nothing goes below it) -->
    <geom name="counter" class="world" type="plane" pos="0.2 0 0.9" size="0.55 0.95 0.01" rgba="0 0 0 0"/>
    <geom name="counter_top" class="deco" type="box" pos="0.2 0 0.895" size="0.56 0.96 0.006" rgba="0.35 0.33 0.32 1"/>

    <!-- stove with a burner ring under the pot -->
    <geom name="stove" class="world" type="box" pos="0.02 -0.55 0.903" size="0.15 0.15 0.003" rgba="0.1 0.1 0.1 1"/>
    <geom name="burner" class="deco" type="cylinder" pos="0.02 -0.55 0.9065" size="0.08 0.0005" rgba="0.75 0.2 0.1 1"/>
    <!-- cutting board under the steak; tray that holds the student ID card by the door -->
    <geom name="board" class="world" type="box" pos="0.24 0.62 0.905" size="0.11 0.08 0.005" rgba="0.7 0.52 0.33 1"/>
    <geom name="id_tray" class="world" type="box" pos="0.6 -0.28 0.925" size="0.03 0.014 0.025" rgba="0.4 0.3 0.25 1"/>

    <!-- the person, across the counter, with a hand at the hand-over point -->
    <body name="person" pos="1.02 0.12 0">
      <geom class="deco" type="capsule" fromto="0 -0.07 0.05 0 -0.07 0.85" size="0.06" rgba="0.25 0.3 0.45 1"/>
      <geom class="deco" type="capsule" fromto="0 0.07 0.05 0 0.07 0.85" size="0.06" rgba="0.25 0.3 0.45 1"/>
      <geom class="deco" type="capsule" fromto="0 0 0.95 0 0 1.38" size="0.14" rgba="0.85 0.45 0.5 1"/>
      <geom class="deco" type="sphere" pos="0 0 1.64" size="0.105" material="skin"/>
      <geom class="deco" type="ellipsoid" pos="0.02 0 1.69" size="0.11 0.115 0.085" rgba="0.25 0.17 0.12 1"/>
      <geom class="deco" type="capsule" fromto="0 0.17 1.42 0.02 0.2 1.05" size="0.04" rgba="0.85 0.45 0.5 1"/>
      <geom class="deco" type="capsule" fromto="0 -0.17 1.42 -0.16 -0.16 1.22" size="0.04" rgba="0.85 0.45 0.5 1"/>
      <geom class="deco" type="capsule" fromto="-0.16 -0.16 1.22 -0.3 -0.12 1.17" size="0.035" material="skin"/>
    </body>
    <body name="human_hand" pos="0.7 -0.0 1.17">
      <geom class="deco" type="sphere" size="0.035" material="skin"/>
      <site name="handover" size="0.01" rgba="1 0.8 0 0.6"/>
    </body>
    <site name="counter_front" pos="0.6 0.0 0.9" size="0.01" rgba="0 0.6 0 0.4"/>
    <site name="counter_side" pos="0.18 0.2 0.9" size="0.01" rgba="0 0.6 0 0.4"/>

    <!-- the arm: pan, shoulder, elbow, wrist roll, wrist pitch, tool roll; gravity-compensated links -->
    <body name="arm_base" pos="0 0 0.9" childclass="arm">
      <geom type="cylinder" pos="0 0 0.03" size="0.09 0.03" material="joint"/>
      <body name="link1" pos="0 0 0.06" gravcomp="1">
        <joint name="j1_pan" axis="0 0 1" range="-2.9 2.9"/>
        <geom type="cylinder" pos="0 0 0.04" size="0.065 0.04"/>
        <body name="link2" pos="0 0 0.1" gravcomp="1">
          <joint name="j2_shoulder" axis="0 1 0" range="-2.0 2.0"/>
          <geom type="cylinder" fromto="0 -0.07 0 0 0.07 0" size="0.06" material="joint"/>
          <geom type="capsule" fromto="0 0 0 0 0 0.42" size="0.05"/>
          <body name="link3" pos="0 0 0.42" gravcomp="1">
            <joint name="j3_elbow" axis="0 1 0" range="-2.6 2.6"/>
            <geom type="cylinder" fromto="0 -0.06 0 0 0.06 0" size="0.05" material="joint"/>
            <geom type="capsule" fromto="0 0 0 0 0 0.34" size="0.04"/>
            <body name="link4" pos="0 0 0.36" gravcomp="1">
              <joint name="j4_wrist_roll" axis="0 0 1" range="-2.9 2.9"/>
              <geom type="cylinder" pos="0 0 0.02" size="0.04 0.03" material="joint"/>
              <body name="link5" pos="0 0 0.06" gravcomp="1">
                <joint name="j5_wrist_pitch" axis="0 1 0" range="-2.1 2.1"/>
                <geom type="cylinder" fromto="0 -0.045 0 0 0.045 0" size="0.035" material="joint"/>
                <body name="hand" pos="0 0 0.06" gravcomp="1">
                  <joint name="j6_tool_roll" axis="0 0 1" range="-6.2 6.2"/>
                  <geom type="cylinder" pos="0 0 0.01" size="0.035 0.012"/>
                  <geom name="palm" type="box" pos="0 0 0.04" size="0.025 0.105 0.015"/>
                  <site name="ee" pos="0 0 0.145" size="0.008" rgba="1 0 0 0.5"/>
                  <body name="finger_left" pos="0 0 0.055" gravcomp="1">
                    <joint name="finger_left" class="finger" axis="0 1 0"/>
                    <geom name="finger_left_link" class="finger" type="box" pos="0 0.008 0.02" size="0.012 0.006 0.02"/>
                    <geom name="finger_left_pad" class="finger" type="box" pos="0 0.006 0.07" size="0.012 0.006 0.035"/>
                  </body>
                  <body name="finger_right" pos="0 0 0.055" gravcomp="1">
                    <joint name="finger_right" class="finger" axis="0 -1 0"/>
                    <geom name="finger_right_link" class="finger" type="box" pos="0 -0.008 0.02" size="0.012 0.006 0.02"/>
                    <geom name="finger_right_pad" class="finger" type="box" pos="0 -0.006 0.07" size="0.012 0.006 0.035"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- containers and drinks -->
    <body name="teapot" pos="0.22 0.33 0.9" childclass="obj">
      <freejoint name="teapot"/>
      <geom type="cylinder" pos="0 0 0.05" size="0.06 0.05" material="ceramic" density="350"/>
      <geom class="deco" type="ellipsoid" pos="0 0 0.1" size="0.06 0.06 0.025" material="ceramic"/>
      <geom class="deco" type="sphere" pos="0 0 0.128" size="0.012" rgba="0.3 0.5 0.4 1"/>
      <geom class="deco" type="capsule" fromto="0.05 0 0.035 0.11 0 0.1" size="0.01" material="ceramic"/>
      <geom class="deco" type="capsule" fromto="-0.055 0 0.085 -0.085 0 0.06" size="0.008" material="ceramic"/>
      <geom class="deco" type="capsule" fromto="-0.085 0 0.06 -0.06 0 0.025" size="0.008" material="ceramic"/>
      <site name="teapot_spout" pos="0.11 0 0.1" size="0.006"/>
    </body>
    <body name="kettle" pos="-0.12 0.42 0.9" childclass="obj">
      <freejoint name="kettle"/>
      <geom type="cylinder" pos="0 0 0.065" size="0.06 0.065" material="metal" density="250"/>
      <geom class="deco" type="capsule" fromto="0.05 0 0.05 0.1 0 0.13" size="0.009" material="metal"/>
      <geom class="deco" type="capsule" fromto="-0.04 0 0.17 0.03 0 0.17" size="0.01" rgba="0.1 0.1 0.1 1"/>
      <geom class="deco" type="capsule" fromto="-0.04 0 0.13 -0.04 0 0.17" size="0.008" rgba="0.1 0.1 0.1 1"/>
      <site name="kettle_spout" pos="0.1 0 0.13" size="0.006"/>
    </body>
    <body name="cup" pos="0.42 0.12 0.9" childclass="obj">
      <freejoint name="cup"/>
      <geom type="cylinder" pos="0 0 0.0375" size="0.035 0.0375" material="ceramic" density="600"/>
      <geom class="deco" type="cylinder" pos="0 0 0.0752" size="0.03 0.0005" rgba="0.55 0.45 0.2 1"/>
      <geom class="deco" type="capsule" fromto="-0.04 0 0.055 -0.04 0 0.025" size="0.007" material="ceramic"/>
    </body>
    <body name="glass" pos="0.42 -0.27 0.9" childclass="obj">
      <freejoint name="glass"/>
      <geom type="cylinder" pos="0 0 0.05" size="0.03 0.05" rgba="0.75 0.88 0.95 0.55" density="500"/>
    </body>
    <body name="jasmine_tea" pos="0.04 0.42 0.9" childclass="obj">
      <freejoint name="jasmine_tea"/>
      <geom type="cylinder" pos="0 0 0.045" size="0.033 0.045" rgba="0.3 0.6 0.35 1" density="400"/>
      <geom class="deco" type="cylinder" pos="0 0 0.0905" size="0.034 0.003" rgba="0.85 0.75 0.3 1"/>
    </body>
    <body name="sparkling_juice" pos="0.3 -0.44 0.9" childclass="obj">
      <freejoint name="sparkling_juice"/>
      <geom type="cylinder" pos="0 0 0.09" size="0.032 0.09" rgba="0.95 0.6 0.15 0.85" density="500"/>
      <geom class="deco" type="cylinder" pos="0 0 0.21" size="0.012 0.03" rgba="0.95 0.6 0.15 0.85"/>
      <geom class="deco" type="cylinder" pos="0 0 0.243" size="0.014 0.005" rgba="0.8 0.1 0.1 1"/>
      <site name="sparkling_juice_spout" pos="0 0 0.245" size="0.006"/>
    </body>

    <!-- vase (fixture) with a flower held in it by the weld "flower_in_vase" -->
    <body name="vase" pos="0.55 0.38 0.9" childclass="obj">
      <geom type="cylinder" pos="0 0 0.08" size="0.045 0.08" rgba="0.35 0.45 0.8 1"/>
      <geom class="deco" type="cylinder" pos="0 0 0.162" size="0.03 0.002" rgba="0.1 0.15 0.35 1"/>
    </body>
    <body name="flower" pos="0.55 0.38 0.94">
      <freejoint name="flower"/>
      <geom name="stem" type="capsule" fromto="0 0 0 0 0 0.32" size="0.006" contype="4" conaffinity="2" rgba="0.2 0.6 0.2 1" density="800" friction="1.5 0.02 0.002" condim="4"/>
      <geom class="deco" type="ellipsoid" pos="0.018 0 0.2" size="0.02 0.004 0.008" euler="0 -0.5 0" rgba="0.25 0.65 0.25 1"/>
      <geom class="deco" type="sphere" pos="0 0 0.335" size="0.016" rgba="0.98 0.85 0.2 1"/>
      <geom class="deco" type="sphere" pos="0.022 0 0.335" size="0.015" rgba="0.95 0.3 0.45 1"/>
      <geom class="deco" type="sphere" pos="-0.022 0 0.335" size="0.015" rgba="0.95 0.3 0.45 1"/>
      <geom class="deco" type="sphere" pos="0 0.022 0.335" size="0.015" rgba="0.95 0.3 0.45 1"/>
      <geom class="deco" type="sphere" pos="0 -0.022 0.335" size="0.015" rgba="0.95 0.3 0.45 1"/>
      <geom class="deco" type="sphere" pos="0 0 0.352" size="0.015" rgba="0.95 0.3 0.45 1"/>
    </body>

    <!-- food -->
    <body name="plate" pos="0.4 -0.12 0.9" childclass="obj">
      <freejoint name="plate"/>
      <geom type="cylinder" pos="0 0 0.009" size="0.072 0.009" material="ceramic" density="700"/>
      <geom class="deco" type="ellipsoid" pos="0.015 0.01 0.022" size="0.03 0.022 0.009" rgba="0.5 0.28 0.15 1"/>
      <geom class="deco" type="sphere" pos="-0.03 -0.02 0.022" size="0.012" rgba="0.3 0.65 0.2 1"/>
      <geom class="deco" type="sphere" pos="-0.025 0.03 0.021" size="0.011" rgba="0.95 0.55 0.15 1"/>
    </body>
    <body name="steak" pos="0.24 0.62 0.91" childclass="obj">
      <freejoint name="steak"/>
      <geom type="box" pos="0 0 0.0125" size="0.06 0.038 0.0125" rgba="0.75 0.3 0.3 1" density="1000"/>
      <geom class="deco" type="box" pos="0.02 0 0.0252" size="0.03 0.006 0.0005" rgba="0.95 0.9 0.85 1"/>
    </body>
    <body name="ice_cream_bowl" pos="0.38 0.42 0.9" childclass="obj">
      <freejoint name="ice_cream_bowl"/>
      <geom type="cylinder" pos="0 0 0.025" size="0.048 0.025" rgba="0.55 0.75 0.9 1" density="600"/>
      <geom class="deco" type="sphere" pos="0.012 0 0.055" size="0.025" rgba="0.98 0.85 0.88 1"/>
      <geom class="deco" type="sphere" pos="-0.015 0.01 0.058" size="0.022" rgba="0.55 0.35 0.2 1"/>
    </body>
    <body name="snack_box" pos="-0.24 0.3 0.9" childclass="obj">
      <freejoint name="snack_box"/>
      <geom type="box" pos="0 0 0.06" size="0.045 0.025 0.06" rgba="0.95 0.8 0.1 1" density="200"/>
      <geom class="deco" type="box" pos="0 0 0.07" size="0.046 0.026 0.02" rgba="0.85 0.15 0.1 1"/>
    </body>
    <body name="energy_bar" pos="0.5 -0.42 0.9" childclass="obj">
      <freejoint name="energy_bar"/>
      <geom type="box" pos="0 0 0.0075" size="0.05 0.0175 0.0075" rgba="0.3 0.2 0.6 1" density="900"/>
    </body>

    <!-- tools -->
    <body name="pot" pos="0.02 -0.55 0.906" childclass="obj">
      <geom type="cylinder" pos="0 0 0.004" size="0.1 0.004" material="metal"/>
      <geom type="box" pos="0.095 0 0.06" size="0.005 0.026 0.056" material="metal"/>
      <geom type="box" pos="0.0823 0.0475 0.06" size="0.005 0.026 0.056" euler="0 0 0.5236" material="metal"/>
      <geom type="box" pos="0.0475 0.0823 0.06" size="0.005 0.026 0.056" euler="0 0 1.0472" material="metal"/>
      <geom type="box" pos="0 0.095 0.06" size="0.005 0.026 0.056" euler="0 0 1.5708" material="metal"/>
      <geom type="box" pos="-0.0475 0.0823 0.06" size="0.005 0.026 0.056" euler="0 0 2.0944" material="metal"/>
      <geom type="box" pos="-0.0823 0.0475 0.06" size="0.005 0.026 0.056" euler="0 0 2.618" material="metal"/>
      <geom type="box" pos="-0.095 0 0.06" size="0.005 0.026 0.056" material="metal"/>
      <geom type="box" pos="-0.0823 -0.0475 0.06" size="0.005 0.026 0.056" euler="0 0 0.5236" material="metal"/>
      <geom type="box" pos="-0.0475 -0.0823 0.06" size="0.005 0.026 0.056" euler="0 0 1.0472" material="metal"/>
      <geom type="box" pos="0 -0.095 0.06" size="0.005 0.026 0.056" euler="0 0 1.5708" material="metal"/>
      <geom type="box" pos="0.0475 -0.0823 0.06" size="0.005 0.026 0.056" euler="0 0 2.0944" material="metal"/>
      <geom type="box" pos="0.0823 -0.0475 0.06" size="0.005 0.026 0.056" euler="0 0 2.618" material="metal"/>
      <geom class="deco" type="cylinder" pos="0 0 0.05" size="0.09 0.002" rgba="0.8 0.55 0.25 1"/>
      <geom class="deco" type="capsule" fromto="-0.1 0 0.1 -0.14 0 0.1" size="0.01" rgba="0.1 0.1 0.1 1"/>
      <geom class="deco" type="capsule" fromto="0.1 0 0.1 0.14 0 0.1" size="0.01" rgba="0.1 0.1 0.1 1"/>
    </body>
    <body name="spatula" pos="0.3 -0.66 0.9" childclass="obj">
      <freejoint name="spatula"/>
      <geom type="capsule" fromto="-0.08 0 0.012 0.06 0 0.012" size="0.011" rgba="0.15 0.15 0.15 1" density="500"/>
      <geom type="box" pos="0.11 0 0.004" size="0.045 0.035 0.003" material="metal" density="2000"/>
    </body>

    <!-- student ID card, resting on the narrow tray by the door -->
    <body name="student_id" pos="0.6 -0.28 0.95" childclass="obj">
      <freejoint name="student_id"/>
      <geom type="box" pos="0 0 0.0015" size="0.0425 0.027 0.0015" rgba="0.95 0.95 0.98 1" density="1200"/>
      <geom class="deco" type="box" pos="-0.02 0 0.00305" size="0.012 0.014 0.0001" rgba="0.3 0.45 0.75 1"/>
      <geom class="deco" type="box" pos="0.015 0.008 0.00305" size="0.02 0.003 0.0001" rgba="0.2 0.2 0.2 1"/>
    </body>

    <!-- cabinet on the counter, door hinged at its -x edge; opening swings the door toward the arm (-y) -->
    <body name="cabinet" pos="-0.15 0.76 0.9" childclass="obj">
      <geom type="box" pos="0 0 0.005" size="0.16 0.15 0.005" material="cabinetwood"/>
      <geom type="box" pos="0 0 0.345" size="0.16 0.15 0.005" material="cabinetwood"/>
      <geom type="box" pos="-0.155 0 0.175" size="0.005 0.15 0.165" material="cabinetwood"/>
      <geom type="box" pos="0.155 0 0.175" size="0.005 0.15 0.165" material="cabinetwood"/>
      <geom type="box" pos="0 0.145 0.175" size="0.15 0.005 0.165" material="cabinetwood"/>
      <geom type="box" pos="0 0.02 0.17" size="0.15 0.12 0.004" material="cabinetwood"/>
      <geom class="deco" type="box" pos="-0.07 0.02 0.06" size="0.04 0.03 0.05" rgba="0.9 0.3 0.1 1"/>
      <geom class="deco" type="box" pos="0.06 0.03 0.07" size="0.05 0.025 0.06" rgba="0.95 0.8 0.1 1"/>
      <geom class="deco" type="cylinder" pos="-0.06 0.02 0.22" size="0.03 0.045" rgba="0.2 0.5 0.8 1"/>
      <geom class="deco" type="box" pos="0.07 0.02 0.23" size="0.045 0.02 0.055" rgba="0.8 0.2 0.5 1"/>
      <body name="cabinet_door" pos="-0.16 -0.163 0.175">
        <joint name="cabinet_hinge" axis="0 0 1" range="-1.8 0" damping="0.3" frictionloss="0.05"/>
        <geom type="box" pos="0.16 0 0" size="0.16 0.006 0.17" material="cabinetwood" density="300"/>
        <geom name="cabinet_knob" type="capsule" fromto="0.28 -0.035 -0.06 0.28 -0.035 0.06" size="0.009" material="metal"/>
        <geom type="box" pos="0.28 -0.02 0.055" size="0.006 0.015 0.006" material="metal"/>
        <geom type="box" pos="0.28 -0.02 -0.055" size="0.006 0.015 0.006" material="metal"/>
        <site name="cabinet_knob" pos="0.28 -0.035 0" size="0.006"/>
      </body>
    </body>

    <!-- the doorway the person walks through: a region on the -y side of the counter -->
    <body name="door" pos="0.62 -0.86 0.0">
      <!-- group 2: drawn in meshcat, hidden in the rendered figures (the camera looks through the doorway) -->
      <geom class="deco" group="2" type="box" pos="-0.47 0 1.1" size="0.04 0.06 1.1" rgba="0.55 0.4 0.3 1"/>
      <geom class="deco" group="2" type="box" pos="0.47 0 1.1" size="0.04 0.06 1.1" rgba="0.55 0.4 0.3 1"/>
      <geom class="deco" group="2" type="box" pos="0 0 2.18" size="0.51 0.06 0.04" rgba="0.55 0.4 0.3 1"/>
      <geom name="door_region" class="deco" group="2" type="box" pos="0 0 1.05" size="0.43 0.16 1.05" rgba="0.4 0.7 1 0.08"/>
    </body>
  </worldbody>

  <actuator>
    <position name="j1_pan" joint="j1_pan" class="arm" ctrlrange="-2.9 2.9"/>
    <position name="j2_shoulder" joint="j2_shoulder" class="arm" ctrlrange="-2.0 2.0"/>
    <position name="j3_elbow" joint="j3_elbow" class="arm" ctrlrange="-2.6 2.6"/>
    <position name="j4_wrist_roll" joint="j4_wrist_roll" class="arm" kp="800" ctrlrange="-2.9 2.9"/>
    <position name="j5_wrist_pitch" joint="j5_wrist_pitch" class="arm" kp="800" ctrlrange="-2.1 2.1"/>
    <position name="j6_tool_roll" joint="j6_tool_roll" class="arm" kp="500" ctrlrange="-6.2 6.2"/>
    <position name="finger_left" joint="finger_left" class="finger"/>
    <position name="finger_right" joint="finger_right" class="finger"/>
  </actuator>

  <equality>
    <weld name="flower_in_vase" body1="vase" body2="flower"/>
  </equality>
</mujoco>
