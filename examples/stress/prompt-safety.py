# Python against the running loop: random operations from the prompt (and from a PyRunner inside the loop) on a
# deposition of ~900 spheres, checking that each took effect or was refused with a documented error and that every
# view of the scene is consistent (py/yade/stress.py). The suite runs 3,000 operations on 1, 2 and 3 threads; the soak:
#   yade -n -x -j2 examples/stress/prompt-safety.py --ops 100000 --seed 1
import sys
from yade import stress
sys.exit(stress.main(sys.argv[1:]))
