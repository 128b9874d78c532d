"""Physical constants of the simulated Khepera world (spec §1), one place for all of them."""

from __future__ import annotations

import math

# --- time ---------------------------------------------------------------
#: Control and sample step in seconds. CH §4.1: "sampled every tenth of a second".
DT = 0.1

# --- robot body (Khepera II with gripper turret) --------------------------
#: Body radius in metres; Ø 55 mm (our choice, the Khepera II's diameter).
ROBOT_RADIUS = 0.0275
#: Wheel axle length in metres (our choice, Khepera II).
AXLE_LENGTH = 0.053
#: Largest wheel speed in m/s; commands beyond it are rejected (our choice).
MAX_WHEEL_SPEED = 0.1
#: Behaviour speeds in m/s (our choice): "fast" and "slow" approach, GMMH §4.
FAST_SPEED = 0.040
SLOW_SPEED = 0.015
#: Fastest turn a behaviour asks for, rad/s (our choice).
MAX_TURN_RATE = math.radians(60.0)
#: Multiplicative Gaussian wheel noise, standard deviation (our choice).
MOTOR_NOISE_SIGMA = 0.05

# --- gripper --------------------------------------------------------------
#: Distance of the grasp point ahead of the robot centre, metres (our choice).
GRASP_DISTANCE = 0.045
#: The claw box in front of the body: forward extent from the centre and half-width
#: (our choice). An object's centre inside it breaks the optical barrier.
CLAW_BOX_NEAR = 0.030
CLAW_BOX_FAR = 0.060
CLAW_BOX_HALF_WIDTH = 0.015
#: The two fingers as discs of this radius that close on an object from its sides
#: (our choice: 2 mm). They need room there: a block pressed against a wall or another
#: block on the side it is gripped from cannot be picked up from that side.
FINGER_RADIUS = 0.002
#: Seconds a full arm move (down to up or back) and a full finger move (open to closed
#: or back) take at speed 1 (spec §1, revised: the Khepera gripper turret moves at a
#: finite speed, so CH §4.1's "arm and finger speeds" stay non-zero for a move's span).
ARM_TRAVEL_TIME = 1.0
FINGER_TRAVEL_TIME = 0.5

# --- objects --------------------------------------------------------------
#: Object radius in metres: cylinders Ø 25 mm (our choice).
OBJECT_RADIUS = 0.0125
#: Gap within which two bodies count as touching, metres (our choice).
TOUCH_TOLERANCE = 0.001

# --- infrared proximity sensors -------------------------------------------
#: Pointing direction of each of the 8 IR sensors relative to the heading, degrees
#: (KiKS layout, spec §1).
IR_DIRECTIONS_DEG = (90.0, 45.0, 10.0, -10.0, -45.0, -90.0, 180.0, 180.0)
#: Where each sensor sits on the body perimeter, degrees; the two rear sensors point
#: straight back from two mounts either side of the tail (our choice).
IR_MOUNTS_DEG = (90.0, 45.0, 10.0, -10.0, -45.0, -90.0, 160.0, -160.0)
#: Lookup table of the IR response: distance from the sensor (m) -> reading
#: (Webots/Enki style; endpoints 0 cm -> 1023 and 5 cm -> 0 from spec §1, the
#: curve between them is our choice: roughly inverse-square near the body).
IR_TABLE_DISTANCE = (0.0, 0.005, 0.010, 0.020, 0.030, 0.040, 0.050)
IR_TABLE_VALUE = (1023.0, 900.0, 700.0, 400.0, 200.0, 80.0, 0.0)
#: Range of the IR sensors, metres: beyond it they read 0.
IR_RANGE = IR_TABLE_DISTANCE[-1]
#: Relative Gaussian noise on an IR reading (spec §1: 1 %).
IR_NOISE_SIGMA = 0.01
IR_MAX = 1023.0

# --- GMMH overhead camera -------------------------------------------------
#: The camera refreshes each robot's view every this many steps (GMMH §7:
#: "slow update of the camera sensor"; the period is our choice).
CAMERA_PERIOD = 3
#: Positions are quantised to this many metres (1 mm, our choice).
CAMERA_QUANTUM = 0.001

# --- arenas ---------------------------------------------------------------
#: CH §4.2: "four foot by four foot environment".
CH_ARENA_SIDE = 4 * 0.3048
#: GMMH §3: training corridors "approximately 230mm wide by 650mm long".
GMMH_CORRIDOR_WIDTH = 0.230
GMMH_CORRIDOR_LENGTH = 0.650
#: GMMH §3: recall arena "600mm in width and 650mm in length".
GMMH_ARENA_WIDTH = 0.600
GMMH_ARENA_LENGTH = 0.650
#: Home ellipse semi-axes, metres (our choice: 60 x 40 mm).
HOME_SEMI_X = 0.060
HOME_SEMI_Y = 0.040
#: Gap between the two twin training corridors, metres (our choice, for drawing).
CORRIDOR_GAP = 0.040
