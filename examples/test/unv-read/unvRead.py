# Facets imported from an I-DEAS universal file (plate.unv: a square plate of 4 triangles, as written by e.g. Salome;
# its edges, rod elements, are skipped) and a few spheres falling on it under gravity.
import os

from yade import ymport

unvFile = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'plate.unv')
facets, nodes, elements = ymport.unv(unvFile, scale=2, shift=(-1, -1, 0), returnConnectivityTable=True, color=(.5, .5, .5))
O.bodies.append(facets)
print('%d facets from %d nodes: %s' % (len(facets), len(nodes), elements))

for x in (-.5, 0, .5):
    O.bodies.append(sphere((x, x / 2, .6 + x / 2), .1))

O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()]),
        InteractionLoop(
                [Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
                [Ip2_FrictMat_FrictMat_FrictPhys()],
                [Law2_ScGeom_FrictPhys_CundallStrack()]
        ),
        NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.4),
]
O.dt = .5 * PWaveTimeStep()
O.saveTmp()
