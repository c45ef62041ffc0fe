"""A copy of the specification's list of the names in a script's namespace (shared/spec/script-namespace.md), so that
test_namespace does not depend on where the specification is; test_namespace checks it against the specification when
that is there."""
TEXT = r'''# Names in a script's namespace

What a script run by the original (`yade script.py`, `yade -x`, or at the prompt) finds defined without importing
anything, grouped by where the name comes from. Besides these, every class of the class reference (`yade.wrapper`)
is a global, and the minieigen types (`Vector3`, `Matrix3`, `Quaternion`, ...) are too. Scripts rely on these
names: `math.pi`, `time.strftime`, `SpherePack()`, `randomDensePack(...)`, `getStress()`, `numpy.array` work
in an unmodified script. The functions are documented in the modules reference (§2.4 of the documentation).

## from yade._utils (81)
`PWaveTimeStep`, `RayleighWaveTimeStep`, `TetrahedronCentralInertiaTensor`, `TetrahedronInertiaTensor`, `TetrahedronSignedVolume`, `TetrahedronVolume`, `TetrahedronWithLocalAxesPrincipal`, `aabbExtrema`, `angularMomentum`, `approxSectionArea`, `bodyNumInteractionsHistogram`, `bodyStressTensors`, `calm`, `cart2spher`, `coordsAndDisplacements`, `createInteraction`, `distApproxRose`, `distApproxSE`, `distIniClump`, `distIniSE`, `fabricTensor`, `flipCell`, `forcesOnCoordPlane`, `forcesOnPlane`, `getBodyIdsContacts`, `getCapillaryStress`, `getDepthProfiles`, `getDepthProfiles_center`, `getDynamicStress`, `getSpheresMass`, `getSpheresVolume`, `getSpheresVolume2D`, `getStress`, `getStressAndTangent`, `getStressProfile`, `getStressProfile_contact`, `getTotalDynamicStress`, `getViscoelasticFromSpheresInteraction`, `growParticle`, `growParticles`, `highlightNone`, `initMPI`, `inscribedCircleCenter`, `insideClump`, `interactionAnglesHistogram`, `intrsOfEachBody`, `kineticEnergy`, `lsSimpleShape`, `maxOverlapRatio`, `momentum`, `nGP`, `negPosExtremeIds`, `normalShearStressTensors`, `numIntrsOfEachBody`, `phiIniCppPy`, `pointInsidePolygon`, `porosity`, `ptInAABB`, `scalarOnColorScale`, `setBodyAngularVelocity`, `setBodyColor`, `setBodyOrientation`, `setBodyPosition`, `setBodyVelocity`, `setContactFriction`, `setNewVerticesOfFacet`, `setRefSe3`, `shiftBodies`, `spher2cart`, `spiralProject`, `stressTensorOfPeriodicCell`, `sumFacetNormalForces`, `sumForces`, `sumTorques`, `totalForceInVolume`, `unbalancedForce`, `voidratio2D`, `voxelPorosity`, `wireAll`, `wireNoSpheres`, `wireNone`

## from math (55)
`acos`, `acosh`, `asin`, `asinh`, `atan`, `atan2`, `atanh`, `cbrt`, `ceil`, `comb`, `copysign`, `cos`, `cosh`, `degrees`, `dist`, `erf`, `erfc`, `exp`, `exp2`, `expm1`, `fabs`, `factorial`, `floor`, `fmod`, `frexp`, `fsum`, `gamma`, `gcd`, `hypot`, `isclose`, `isfinite`, `isinf`, `isnan`, `isqrt`, `lcm`, `ldexp`, `lgamma`, `log`, `log10`, `log1p`, `log2`, `modf`, `nextafter`, `perm`, `pow`, `prod`, `radians`, `remainder`, `sin`, `sinh`, `sqrt`, `tan`, `tanh`, `trunc`, `ulp`

## from yade.system (52)
`CapillaryCohesiveLaw`, `CapillaryLaw`, `CapillaryParameters`, `CentralGravityEngine`, `DirecResearchEngine`, `ElasticContactInteraction`, `ElasticMat`, `GLDrawCpmPhys`, `GranularMat`, `Ig2_ChainedCylinder_ChainedCylinder_ScGeom`, `Ig2_Sphere_Sphere_L3Geom_Inc`, `Ig2_Sphere_Sphere_L6Geom_Inc`, `Ig2_Wall_Sphere_L3Geom_Inc`, `InteractionDispatchers`, `InteractionGeometry`, `InteractionGeometryDispatcher`, `InteractionGeometryFunctor`, `InteractionPhysics`, `InteractionPhysicsDispatcher`, `InteractionPhysicsFunctor`, `InterpolatingSpiralEngine`, `Ip2_2xCohFrictMat_CohFrictPhys`, `Ip2_2xCohFrictMat_NormalInelasticityPhys`, `Ip2_BMP_BMP_CSPhys`, `Ip2_FrictMat_FrictMat_CapillaryLawPhys`, `Ip2_FrictMat_FrictMat_NormShearPhys`, `Ip2_SimleViscoelasticMat_SimpleViscoelasticMat_SimpleViscoelasticPhys`, `JumpChangeSe3`, `Law2_ScGeom_CohFrictPhys_CohesionMoment`, `Law2_ScGeom_CohFrictPhys_ElasticPlastic`, `Law2_ScGeom_FrictPhys_Basic`, `Law2_ScGeom_NormalInelasticityPhys_NormalInelasticity`, `Law2_Spheres_Viscoelastic_SimpleViscoelastic`, `MomentEngine`, `NormalInelasticityLaw`, `NormalInteraction`, `NormalShearInteraction`, `OpenGLRenderingEngine`, `PeriodicPythonRunner`, `RockJointLawRelationships`, `SimpleElasticRelationships`, `SimpleElasticRelationshipsWater`, `SimpleViscoelasticMat`, `SimpleViscoelasticPhys`, `SpiralEngine`, `SpiralInteractionLocator2d`, `Tetra2TetraBang`, `TetraAABB`, `TetraBang`, `TetraLaw`, `TetraMold`, `ef2_Spheres_Elastic_ElasticLaw`

## from yade.utils (42)
`NormalRestitution2DampingRate`, `SpherePWaveTimeStep`, `TableParamReader`, `aabbDim`, `aabbExtrema2d`, `aabbWalls`, `avgNumInteractions`, `box`, `clumpTemplate`, `defaultMaterial`, `encodeVideoFromFrames`, `facet`, `facetBox`, `facetCylinder`, `fractionalBox`, `levelSetBody`, `loadVars`, `makeVideo`, `perpendicularArea`, `phiIniPy`, `plotDirections`, `plotNumInteractionsHistogram`, `polyhedron`, `psd`, `randomColor`, `randomOrientation`, `randomizeColors`, `readParamsFromTable`, `replaceCollider`, `runningInBatch`, `saveVars`, `sphere`, `tetra`, `tetraPoly`, `trackPerfomance`, `typedEngine`, `uniaxialTestFeatures`, `vmData`, `voxelPorosityTriaxial`, `waitIfBatch`, `wall`, `xMirror`

## from yade._minieigenHP (23)
`AlignedBox2`, `AlignedBox3`, `HP1`, `HP2`, `Matrix3`, `Matrix3c`, `Matrix6`, `Matrix6c`, `MatrixX`, `MatrixXc`, `Quaternion`, `Vector2`, `Vector2c`, `Vector2i`, `Vector3`, `Vector3c`, `Vector3i`, `Vector4`, `Vector6`, `Vector6c`, `Vector6i`, `VectorX`, `VectorXc`

## modules (name = module) (21)
`_io = io`, `argparse = argparse`, `doctest = doctest`, `geom = yade.geom`, `gts = gts`, `inspect = inspect`, `itertools = itertools`, `math = math`, `mpmath = mpmath`, `numpy = numpy`, `os = os`, `pack = yade.pack`, `random = random`, `remote = yade`, `standard_library = future.standard_library`, `sys = sys`, `time = time`, `types = types`, `utils = yade.utils`, `warnings = warnings`, `yade = yade`

## from yade.pack (15)
`SpherePack_toSimulation`, `filterSpherePack`, `gtsSurface2Facets`, `gtsSurfaceBestFitOBB`, `hexaNet`, `inConvexPolyhedron`, `inGtsSurface_py`, `inHalfSpace`, `inSpace`, `randomDensePack`, `randomPeriPack`, `regularHexa`, `regularOrtho`, `revolutionSurfaceMeridians`, `sweptPolylines2gtsSurface`

## from yade._packPredicates (14)
`Predicate`, `PredicateBoolean`, `PredicateDifference`, `PredicateIntersection`, `PredicateSymmetricDifference`, `PredicateUnion`, `inAlignedBox`, `inCylinder`, `inEllipsoid`, `inGtsSurface`, `inHyperboloid`, `inParallelepiped`, `inSphere`, `notInNotch`

## str (7)
`debugbuild`, `libDir`, `libPATH`, `prefix`, `prog`, `suffix`, `version`

## float (5)
`e`, `inf`, `nan`, `pi`, `tau`

## from builtins (3)
`map`, `object`, `range`

## list (3)
`args`, `defaultEngines`, `features`

## from __main__ (2)
`checkVersions`, `userSession`

## from yade._packSpheres (2)
`SpherePack`, `SpherePackIterator`

## ArgumentParser (1)
`par`

## Namespace (1)
`opts`

## NoneType (1)
`gui`

## Omega (1)
`O`

## _Feature (1)
`print_function`

## bool (1)
`vectorize`

## from numpy (1)
`arange`

## from past.builtins.misc (1)
`execfile`

## from yade._packObb (1)
`cloudBestFitOBB`

## from yade.libVersions (1)
`printAllVersions`

## version_info (1)
`v`

## Old class names (from yade.system)
Each old name, called, warns (DeprecationWarning: the class was renamed or replaced, update the script) and
builds the current class with the same arguments:

| old name | current class |
|---|---|
| `CapillaryCohesiveLaw` | `CapillaryLaw` |
| `CapillaryLaw` | `Law2_ScGeom_CapillaryPhys_Capillarity` |
| `CapillaryParameters` | `CapillaryPhys` |
| `CentralGravityEngine` | `CentralConstantAccelerationEngine` |
| `DirecResearchEngine` | `Disp2DPropLoadEngine` |
| `ElasticContactInteraction` | `FrictPhys` |
| `ElasticMat` | `ElastMat` |
| `GLDrawCpmPhys` | `Gl1_CpmPhys` |
| `GranularMat` | `FrictMat` |
| `Ig2_ChainedCylinder_ChainedCylinder_ScGeom` | `Ig2_ChainedCylinder_ChainedCylinder_ScGeom6D` |
| `Ig2_Sphere_Sphere_L3Geom_Inc` | `Ig2_Sphere_Sphere_L3Geom` |
| `Ig2_Sphere_Sphere_L6Geom_Inc` | `Ig2_Sphere_Sphere_L6Geom` |
| `Ig2_Wall_Sphere_L3Geom_Inc` | `Ig2_Wall_Sphere_L3Geom` |
| `InteractionDispatchers` | `InteractionLoop` |
| `InteractionGeometry` | `IGeom` |
| `InteractionGeometryDispatcher` | `IGeomDispatcher` |
| `InteractionGeometryFunctor` | `IGeomFunctor` |
| `InteractionPhysics` | `IPhys` |
| `InteractionPhysicsDispatcher` | `IPhysDispatcher` |
| `InteractionPhysicsFunctor` | `IPhysFunctor` |
| `InterpolatingSpiralEngine` | `InterpolatingHelixEngine` |
| `Ip2_2xCohFrictMat_CohFrictPhys` | `Ip2_CohFrictMat_CohFrictMat_CohFrictPhys` |
| `Ip2_2xCohFrictMat_NormalInelasticityPhys` | `Ip2_2xNormalInelasticMat_NormalInelasticityPhys` |
| `Ip2_BMP_BMP_CSPhys` | `Ip2_2xFrictMat_CSPhys` |
| `Ip2_FrictMat_FrictMat_CapillaryLawPhys` | `Ip2_FrictMat_FrictMat_CapillaryPhys` |
| `Ip2_FrictMat_FrictMat_NormShearPhys` | `Ip2_FrictMat_FrictMat_FrictPhys` |
| `Ip2_SimleViscoelasticMat_SimpleViscoelasticMat_SimpleViscoelasticPhys` | `Ip2_ViscElMat_ViscElMat_ViscElPhys` |
| `JumpChangeSe3` | `StepDisplacer` |
| `Law2_ScGeom_CohFrictPhys_CohesionMoment` | `Law2_ScGeom6D_CohFrictPhys_CohesionMoment` |
| `Law2_ScGeom_CohFrictPhys_ElasticPlastic` | `Law2_ScGeom_CohFrictPhys_CohesionMoment` |
| `Law2_ScGeom_FrictPhys_Basic` | `Law2_ScGeom_FrictPhys_CundallStrack` |
| `Law2_ScGeom_NormalInelasticityPhys_NormalInelasticity` | `Law2_ScGeom6D_NormalInelasticityPhys_NormalInelasticity` |
| `Law2_Spheres_Viscoelastic_SimpleViscoelastic` | `Law2_ScGeom_ViscElPhys_Basic` |
| `MomentEngine` | `TorqueEngine` |
| `NormalInelasticityLaw` | `Law2_ScGeom_NormalInelasticityPhys_NormalInelasticity` |
| `NormalInteraction` | `NormPhys` |
| `NormalShearInteraction` | `NormShearPhys` |
| `OpenGLRenderingEngine` | `OpenGLRenderer` |
| `PeriodicPythonRunner` | `PyRunner` |
| `RockJointLawRelationships` | `Ip2_2xCohFrictMat_NormalInelasticityPhys` |
| `SimpleElasticRelationships` | `Ip2_FrictMat_FrictMat_NormShearPhys` |
| `SimpleElasticRelationshipsWater` | `Ip2_Frictmat_FrictMat_CapillaryLawPhys` |
| `SimpleViscoelasticMat` | `ViscElMat` |
| `SimpleViscoelasticPhys` | `ViscElPhys` |
| `SpiralEngine` | `HelixEngine` |
| `SpiralInteractionLocator2d` | `HelixInteractionLocator2d` |
| `Tetra2TetraBang` | `Ig2_Tetra_Tetra_TTetraGeom` |
| `TetraAABB` | `Bo1_Tetra_Aabb` |
| `TetraBang` | `TTetraGeom` |
| `TetraLaw` | `TetraVolumetricLaw` |
| `TetraMold` | `Tetra` |
| `ef2_Spheres_Elastic_ElasticLaw` | `Law2_ScGeom_FrictPhys_Basic` |
'''
