# A rotating drum: a cylinder of facets about the horizontal y axis, filled with a few thousand spheres by a
# CircularFactory (a region coaxial with the drum), then turned by a RotationEngine. Run with:
#   yade -n -x -j1 examples/drum.py [--spheres N] [--fill N] [--steps N] [--omega RAD_PER_S]
# It prints the filling (spheres made, their mass against massFlowRate·t) and the steps/s of the rotating drum
# (doc/performance.md, "A rotating drum").
import argparse
import sys
import time

from yade import geom, utils

ap = argparse.ArgumentParser(prog='drum.py')
ap.add_argument('--spheres', type=int, default=3000, help='spheres the factory makes (maxParticles)')
ap.add_argument('--fill', type=int, default=60000, help='at most this many steps to make them and let them settle')
ap.add_argument('--steps', type=int, default=2000, help='steps of the rotating drum, timed')
ap.add_argument('--omega', type=float, default=2., help='angular velocity of the drum [rad/s]')
args = ap.parse_args(sys.argv[1:])

R, length, r = .3, .2, .006
O.materials.append(FrictMat(young=1e7, poisson=.25, density=2600, frictionAngle=radians(30), label='grains'))
# the drum: its axis along y (the cylinder's z axis turned by -90° about x), closed at both ends
drum = O.bodies.append(geom.facetCylinder((0, 0, 0), R, length, orientation=Quaternion((1, 0, 0), -pi / 2), segmentsNumber=40,
                                          wallMask=7, material='grains'))
factory = CircularFactory(center=(0, 0, 0), radius=R - 2 * r, length=length - 2 * r, normal=(0, 1, 0), rMin=.8 * r, rMax=1.2 * r,
                          massFlowRate=200., maxParticles=args.spheres, materialId=0, label='factory')
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack()]),
    factory,
    NewtonIntegrator(gravity=(0, 0, -9.81), damping=.3, label='newton'),
]
O.dt = .5 * utils.SpherePWaveTimeStep(.8 * r, 2600, 1e7)

# filling: the factory makes spheres at massFlowRate until maxParticles; they fall and settle in the drum's bottom
t0 = time.time()
for chunk in range(args.fill // 1000):
    O.run(1000, True)
    if factory.numParticles >= args.spheres and O.interactions.countReal() > factory.numParticles and utils.unbalancedForce() < .1:
        break
print('filled: %d spheres, %.3f kg made (massFlowRate×t = %.3f kg, the factory stopped at maxParticles), %d steps, %.1f s'
      % (factory.numParticles, factory.totalMass, factory.massFlowRate * O.time, O.iter, time.time() - t0))

O.engines = O.engines[:3] + [RotationEngine(ids=drum, rotationAxis=(0, 1, 0), angularVelocity=args.omega, rotateAroundZero=True,
                                            zeroPoint=(0, 0, 0), label='rotation')] + O.engines[3:]
what = 'rotating at %g rad/s' % args.omega
t0 = time.time()
O.run(args.steps, True)
dt = time.time() - t0
print('drum %s: %d steps, %.0f steps/s, %d spheres, %d contacts' % (what, args.steps, args.steps / dt, factory.numParticles,
                                                                 O.interactions.countReal()))
