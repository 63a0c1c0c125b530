# The default scene with PERTS's proof of optimality on: a plan with more buffers than the
# relaxation's bound is followed by a search of the grasp model for a plan with fewer, up to
# 2e8 checks (about 20 s); none there proves the plan optimal (proven_buffer_bound). For the
# experiments that count the plans proven optimal; plain planning leaves it off.
extends: shelf_scene.yaml
planner:
  perts_prove_checks: 200000000
