"""The scene generators (:yref:`FileGenerator`): :yref:`TriaxialTest` and :yref:`SimpleShear` build their scenes here,
from their attributes (declared in C++, pkg/common/FileGenerator.hpp), with the package's own tools (pack.SpherePack,
utils.aabbWalls, utils.sphere).

``generate(out)`` builds the scene in a scene of its own (the current one is left as it is; a running simulation is
paused, as by O.switchScene) and saves it to *out*; ``load()`` generates to a temporary file and loads it into the
current scene. See doc/decisions.md, "Preprocessors".
"""
import math
import os
import tempfile

from . import wrapper

_scratch = [None]  # the index of the scene generators build in


class _InScratchScene:
    """A with-block run in a scene of its own (O.switchToScene), which is emptied again at the end."""

    def __enter__(self):
        O = wrapper.Omega()
        self.orig = O.thisScene
        i = _scratch[0]
        if i is not None and i != self.orig:
            try:
                O.switchToScene(i)
            except IndexError:  # (O.reset() dropped it)
                i = None
        if i is None or i == self.orig:
            i = O.addScene()
            O.switchToScene(i)
        _scratch[0] = i
        O.resetThisScene()
        return O

    def __exit__(self, *exc):
        O = wrapper.Omega()
        O.resetThisScene()
        O.switchToScene(self.orig)
        return False


def _generate(self, out):
    """Generate scene, save to given file"""
    if not isinstance(out, str) or not out:
        raise ValueError('%s.generate needs the name of the file to save to.' % type(self).__name__)
    build = _builders.get(type(self).__name__)
    if build is None:
        raise NotImplementedError('%s has no scene generator in this version.' % type(self).__name__)
    with _InScratchScene() as O:
        build(self, O)
        O.save(out)


def _load(self):
    """Generate scene, save to temporary file and load immediately"""
    fd, name = tempfile.mkstemp(prefix='yade-%s-' % type(self).__name__, suffix='.yade.gz')
    os.close(fd)
    try:
        self.generate(name)
        wrapper.Omega().load(name)
    finally:
        os.unlink(name)


# ---------------------------------------------------------------------------------------------------------- TriaxialTest
# (the cloud's porosity: "You should keep the default value of porosity (n~0.7)", the class's FAQ)
_CLOUD_POROSITY = 0.7


def _triaxialBox(tt, porosity=_CLOUD_POROSITY):
    """The cloud's box: the given corners, or, with radiusMean given, scaled (but along fixedBoxDims) so that
    numberOfGrains spheres of that mean radius fill it at the cloud's porosity."""
    from yade.minieigenHP import Vector3
    lo, hi = Vector3(tt.lowerCorner), Vector3(tt.upperCorner)
    dim = hi - lo
    if not min(dim) > 0:
        raise ValueError('TriaxialTest: upperCorner %s must exceed lowerCorner %s along every axis.' % (hi, lo))
    if tt.radiusMean <= 0:
        return lo, hi
    fixed = [k for k, a in enumerate('xyz') if a in tt.fixedBoxDims]
    if len(fixed) > 2:
        raise ValueError('TriaxialTest.fixedBoxDims=%r: at most two of x, y, z may be fixed.' % tt.fixedBoxDims)
    s = tt.radiusStdDev
    solid = tt.numberOfGrains * 4. / 3 * math.pi * tt.radiusMean ** 3 * (1 + s * s)  # (E[r³] of r uniform in r(1±s))
    V = solid / (1 - porosity)
    free = [k for k in range(3) if k not in fixed]
    f = (V / (dim[0] * dim[1] * dim[2])) ** (1. / len(free))
    for k in free:
        dim[k] *= f
    return lo, lo + dim


def _triaxialTest(tt, O):
    from yade import pack, utils
    from yade.minieigenHP import Vector3
    W = wrapper
    if tt.numberOfGrains <= 0 and not tt.importFilename:
        raise ValueError('TriaxialTest.numberOfGrains must be positive (got %d).' % tt.numberOfGrains)
    if not 0 <= tt.radiusStdDev < 1:
        raise ValueError('TriaxialTest.radiusStdDev must be in [0,1) (got %g).' % tt.radiusStdDev)
    sp = pack.SpherePack()
    if tt.importFilename:
        sp.load(tt.importFilename)
        if len(sp) == 0:
            raise ValueError('TriaxialTest.importFilename=%r holds no sphere.' % tt.importFilename)
        lo, hi = sp.aabb()
    else:
        # (a cloud of a prescribed radius that does not fit: a looser one, in a box 10 % larger along its free axes)
        porosity = _CLOUD_POROSITY
        for attempt in range(10):
            lo, hi = _triaxialBox(tt, porosity)
            sp = pack.SpherePack()
            n = sp.makeCloud(lo, hi, rMean=tt.radiusMean, rRelFuzz=tt.radiusStdDev, num=tt.numberOfGrains, porosity=porosity, seed=tt.seed)
            if n >= tt.numberOfGrains or tt.radiusMean <= 0:
                break
            porosity = 1 - (1 - porosity) / 1.1 ** 3
        if n < tt.numberOfGrains:
            raise RuntimeError('TriaxialTest: only %d of the %d spheres fit in the box %s...%s (radiusMean=%g).' % (n, tt.numberOfGrains, lo, hi, tt.radiusMean))
    spheresMat = O.materials.append(W.FrictMat(young=tt.sphereYoungModulus, poisson=tt.sphereKsDivKn, density=tt.density,
                                               frictionAngle=math.radians(tt.compactionFrictionDeg), label='spheres'))
    wallsMat = O.materials.append(W.FrictMat(young=tt.boxYoungModulus, poisson=tt.boxKsDivKn, density=tt.density,
                                             frictionAngle=math.radians(tt.boxFrictionDeg), label='walls'))
    # the six boundaries first (ids 0...5, in the order of TriaxialStressController's default wall ids)
    center, half = (lo + hi) * .5, (hi - lo) * .5
    if tt.wallWalls or tt.facetWalls:
        walls = []
        for axis in range(3):
            for sgn in (-1, 1):
                c = Vector3(center)
                c[axis] += sgn * half[axis]
                if tt.wallWalls:
                    walls.append(utils.wall(c, axis, material=wallsMat))
                else:
                    # one triangle covering the face (oversized), in the face's plane
                    a, b = (axis + 1) % 3, (axis + 2) % 3
                    e = Vector3(half) * tt.wallOversizeFactor
                    v = []
                    for da, db in ((-1, -1), (3, -1), (-1, 3)):
                        p = Vector3(c)
                        p[a] += da * e[a]
                        p[b] += db * e[b]
                        v.append(p)
                    walls.append(utils.facet(v, material=wallsMat, wire=True))
    else:
        walls = utils.aabbWalls([lo, hi], thickness=tt.thickness, oversizeFactor=tt.wallOversizeFactor, material=wallsMat, fixed=True, wire=True)
    O.bodies.append(walls)
    for c, r in sp:
        O.bodies.append(utils.sphere(c, r, material=spheresMat))
    triax = W.TriaxialCompressionEngine(
        wall_left_id=0, wall_right_id=1, wall_bottom_id=2, wall_top_id=3, wall_back_id=4, wall_front_id=5,
        internalCompaction=tt.internalCompaction, maxMultiplier=tt.maxMultiplier, finalMaxMultiplier=tt.finalMaxMultiplier,
        radiusControlInterval=tt.radiusControlInterval, max_vel=tt.maxWallVelocity, stiffnessUpdateInterval=tt.wallStiffnessUpdateInterval,
        sigmaIsoCompaction=tt.sigmaIsoCompaction, sigmaLateralConfinement=tt.sigmaLateralConfinement, strainRate=tt.strainRate,
        StabilityCriterion=tt.StabilityCriterion, autoCompressionActivation=tt.autoCompressionActivation, autoUnload=tt.autoUnload,
        autoStopSimulation=tt.autoStopSimulation, frictionAngleDegree=tt.sphereFrictionDeg, noFiles=tt.noFiles, Key=tt.Key,
        thickness=0 if (tt.wallWalls or tt.facetWalls) else tt.thickness)
    bo1 = [W.Bo1_Sphere_Aabb(), W.Bo1_Wall_Aabb() if tt.wallWalls else (W.Bo1_Facet_Aabb() if tt.facetWalls else W.Bo1_Box_Aabb())]
    ig2 = [W.Ig2_Sphere_Sphere_ScGeom(),
           W.Ig2_Wall_Sphere_ScGeom() if tt.wallWalls else (W.Ig2_Facet_Sphere_ScGeom() if tt.facetWalls else W.Ig2_Box_Sphere_ScGeom())]
    engines = [W.ForceResetter(),
               W.InsertionSortCollider(bo1),
               W.InteractionLoop(ig2, [W.Ip2_FrictMat_FrictMat_FrictPhys()], [W.Law2_ScGeom_FrictPhys_CundallStrack()]),
               W.GlobalStiffnessTimeStepper(timeStepUpdateInterval=tt.timeStepUpdateInterval, defaultDt=tt.defaultDt),
               triax]
    if not tt.noFiles:
        engines.append(W.TriaxialStateRecorder(iterPeriod=tt.recordIntervalIter, file=tt.WallStressRecordFile + tt.Key))
    engines.append(W.NewtonIntegrator(damping=tt.dampingForce))
    O.engines = engines
    O.dt = tt.defaultDt if tt.defaultDt > 0 else 0.8 * utils.PWaveTimeStep()


# ----------------------------------------------------------------------------------------------------------- SimpleShear
def _simpleShear(ss, O):
    from yade import pack, utils
    from yade.minieigenHP import Vector3
    W = wrapper
    L, H, Wd, t = ss.length, ss.height, ss.width, ss.thickness
    if not (L > 0 and H > 0 and Wd > 0 and t > 0):
        raise ValueError('SimpleShear: length, height, width and thickness must be positive.')
    spheresMat = O.materials.append(W.FrictMat(young=ss.matYoungModulus, poisson=ss.matPoissonRatio, density=ss.density,
                                               frictionAngle=math.radians(ss.matFrictionDeg), label='spheres'))
    smoothMat = O.materials.append(W.FrictMat(young=ss.matYoungModulus, poisson=ss.matPoissonRatio, density=ss.density,
                                              frictionAngle=0, label='smoothBoxes'))
    h = t / 2

    def plate(c, e, mat):
        return utils.box(Vector3(*c), Vector3(*e), material=mat, fixed=True, wire=True)
    # ids as the simple shear engines' defaults: left 0, lower 1, right 2, upper 3, back 4, front 5
    O.bodies.append([
        plate((-h, H / 2, Wd / 2), (h, H / 2 + t, Wd / 2), smoothMat),
        plate((L / 2, -h, Wd / 2), (L / 2 + t, h, Wd / 2 + t), spheresMat),
        plate((L + h, H / 2, Wd / 2), (h, H / 2 + t, Wd / 2), smoothMat),
        plate((L / 2, H + h, Wd / 2), (L / 2 + t, h, Wd / 2 + t), spheresMat),
        plate((L / 2, H / 2, -h), (L / 2 + t, H / 2 + t, h), smoothMat),
        plate((L / 2, H / 2, Wd + h), (L / 2 + t, H / 2 + t, h), smoothMat)])
    sp = pack.SpherePack()
    sp.makeCloud((0, 0, 0), (L, H, Wd), rMean=H / 10, rRelFuzz=.1, seed=1)
    for c, r in sp:
        O.bodies.append(utils.sphere(c, r, material=spheresMat))
    engines = [W.ForceResetter(),
               W.InsertionSortCollider([W.Bo1_Sphere_Aabb(), W.Bo1_Box_Aabb()]),
               W.InteractionLoop([W.Ig2_Sphere_Sphere_ScGeom(), W.Ig2_Box_Sphere_ScGeom()], [W.Ip2_FrictMat_FrictMat_FrictPhys()],
                                 [W.Law2_ScGeom_FrictPhys_CundallStrack()]),
               W.GlobalStiffnessTimeStepper(timeStepUpdateInterval=ss.timeStepUpdateInterval)]
    if ss.gravApplied:
        engines.append(W.GravityEngine(gravity=ss.gravity, warnOnce=False))
    # the oedometric compression up to 2 MPa
    engines += [W.KinemCTDEngine(compSpeed=.5, targetSigma=2000, label='compressor'), W.NewtonIntegrator(damping=.2)]
    O.engines = engines
    O.dt = .8 * utils.PWaveTimeStep()


_builders = {'TriaxialTest': _triaxialTest, 'SimpleShear': _simpleShear}

wrapper.FileGenerator.generate = _generate
wrapper.FileGenerator.load = _load
