# A hopper of clumped grains discharging onto a floor, written the original's way (issue 18): no imports beyond sys,
# the classes, SpherePack, geom and utils of the script's namespace.
#   yade -n -x examples/clumps/hopper.py [clumps [steps]]
# The grains are dyads and trimers (SpherePack clump templates placed by makeClumpCloud, appended by toSimulation as
# clumps), poured into a bunker of facets whose outlet lets them fall onto a floor. A PyRunner checks at every stage
# that O.bodies' counts, ids and clump flags are consistent; the run is saved in the middle (O.saveTmp), and loading
# it and running on gives the same end state to the bit.
import sys

nClumps = int(sys.argv[1]) if len(sys.argv) > 1 else 300
nSteps = int(sys.argv[2]) if len(sys.argv) > 2 else 20000

O.materials.append(FrictMat(young=5e6, poisson=.3, frictionAngle=radians(30), density=2600, label='grains'))
hopper = O.bodies.append(geom.facetBunker((0, 0, 1.2), dBunker=.6, dOutput=.2, hBunker=.4, hOutput=.3, hPipe=.05, segmentsNumber=16,
                                          wallMask=4))
floor = O.bodies.append(utils.wall((0, 0, 0), axis=2))

dyad = SpherePack([((0, 0, 0), .015), ((.02, 0, 0), .015)])
trimer = SpherePack([((0, 0, 0), .014), ((.018, 0, 0), .012), ((0, .018, 0), .012)])
sp = SpherePack()
placed = sp.makeClumpCloud((-.19, -.19, .82), (.19, .19, 1.18), [dyad, trimer], num=nClumps, seed=1)
sp.toSimulation(material='grains')

O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb(), Bo1_Wall_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                        [Law2_ScGeom_FrictPhys_CundallStrack()]),
        NewtonIntegrator(gravity=(0, 0, -9.81), damping=.3),
        PyRunner(iterPeriod=500, command='checkBodies()', label='checker'),
]
O.dt = .5 * PWaveTimeStep()

nBodies = len(O.bodies)
clumpIds = sorted(b.id for b in O.bodies if b.isClump)
checks = 0


def checkBodies():
    """Counts, ids and flags of O.bodies as built: every clump's members name it, no member of a clump touches
    another of the same clump, nothing appeared or vanished."""
    global checks
    bodies = list(O.bodies)
    if len(bodies) != nBodies or len(O.bodies) != nBodies:
        raise RuntimeError('%d bodies (%d slots), built with %d' % (len(bodies), len(O.bodies), nBodies))
    clumps = [b for b in bodies if b.isClump]
    if [b.id for b in clumps] != clumpIds:
        raise RuntimeError('the clumps are not those built')
    for i, b in enumerate(bodies):
        if b.id != i:
            raise RuntimeError('O.bodies[%d] has id %d' % (i, b.id))
        if b.isClumpMember and (not O.bodies[b.clumpId].isClump or b.id not in O.bodies[b.clumpId].shape.ids):
            raise RuntimeError('member #%d: its clump #%d does not list it' % (b.id, b.clumpId))
    for c in clumps:
        if [O.bodies[i].clumpId for i in c.shape.ids] != [c.id] * len(c.shape.ids) or c.bounded or not c.aspherical:
            raise RuntimeError('clump #%d: members %s, flags bounded=%s aspherical=%s' % (c.id, c.shape.ids, c.bounded, c.aspherical))
    for I in O.interactions:
        a, b = O.bodies[I.id1], O.bodies[I.id2]
        if a.isClump or b.isClump or (a.isClumpMember and b.isClumpMember and a.clumpId == b.clumpId):
            raise RuntimeError('interaction #%d+#%d within a clump, or of a clump body' % (I.id1, I.id2))
    checks += 1


def endState():
    return [tuple(b.state.pos) + tuple(b.state.vel) + tuple(b.state.ori) + tuple(b.state.angVel) for b in O.bodies]


def report(what):
    out = [c for c in O.bodies if c.isClump and c.state.pos[2] < .45]
    onFloor = [c for c in out if c.state.pos[2] < .1]
    print('%s: t=%.3f s, %d clumps of %d below the outlet (%d on the floor), %d contacts' % (what, O.time, len(out), len(clumpIds), len(onFloor),
                                                                                            O.interactions.countReal()))


print('hopper: %d clumps (%d spheres), %d facets, dt=%.3g s' % (placed, len([b for b in O.bodies if b.isClumpMember]), len(hopper), O.dt))
checkBodies()
O.run(nSteps // 2, True)
report('half way')
O.saveTmp('half')
O.run(nSteps - nSteps // 2, True)
report('end')
end = endState()
O.loadTmp('half')
O.run(nSteps - nSteps // 2, True)
if endState() != end:
    raise RuntimeError('the run from the middle does not give the same end state')
checkBodies()
print('hopper: the run loaded from the middle ends the same to the bit; %d consistency checks passed' % checks)
