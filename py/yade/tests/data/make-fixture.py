# Writes the saved-scene fixtures of test_save.TestOldFiles: run by an earlier build (or a build of another precision)
#   yade -n -x make-fixture.py OUTPUT...      (each OUTPUT a file name: .xml for XML, else binary)
# The values are set exactly here, so that the test can check them without our own output.
import sys
O.reset()
O.materials.append(FrictMat(young=1.25e6, poisson=.25, density=2500, frictionAngle=.5, label='grains'))
O.bodies.append(utils.wall((0, 0, 0), axis=2))
for i in range(3):
    b = utils.sphere((.25 * i, .5, .125), .125, material='grains')
    b.state.vel = (1, -2, .5 * i)
    O.bodies.append(b)
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], label='collider'),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                             [Law2_ScGeom_FrictPhys_CundallStrack()]),
             NewtonIntegrator(gravity=(0, 0, -10), damping=.25, label='newton')]
O.dt = 1e-4
O.tags['fixture'] = 'yes'
for f in sys.argv[1:]:
    O.save(f)
