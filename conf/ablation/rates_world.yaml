# @package _global_
# Ablation row: angular rates in the world frame, as the thesis code read them (pybullet's
# getBaseVelocity), for the observation, the angular penalty and the falling flag; gaitlab
# rotates them into the body frame (DESIGN §4.1). They differ once the robot has turned.
variant: rates_world
env:
  angular_rate_frame: world
