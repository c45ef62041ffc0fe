<?xml version="1.0" encoding="utf-8"?>
<yade format="1" real="double">
 <object class="Scene" id="1">
  <dt>0.0001</dt>
  <iter>0</iter>
  <subStepping>0</subStepping>
  <time>0</time>
  <stopAtIter>0</stopAtIter>
  <stopAtTime>0</stopAtTime>
  <isPeriodic>0</isPeriodic>
  <trackEnergy>0</trackEnergy>
  <doSort>0</doSort>
  <runInternalConsistencyChecks>1</runInternalConsistencyChecks>
  <selectedBody>-1</selectedBody>
  <tags>
   <s>author=unknown~(unknown@vm)</s>
   <s>user=unknown</s>
   <s>isoTime=20261218T180142</s>
   <s>id=20261218T180142p27874</s>
   <s>d.id=20261218T180142p27874</s>
   <s>id.d=20261218T180142p27874</s>
   <s>fixture=yes</s>
  </tags>
  <engines>
   <item class="ForceResetter" id="2">
    <dead>0</dead>
    <label/>
    <ompThreads>-1</ompThreads>
   </item>
   <item class="InsertionSortCollider" id="3">
    <dead>0</dead>
    <label>collider</label>
    <ompThreads>-1</ompThreads>
    <boundDispatcher class="BoundDispatcher" id="4">
     <dead>0</dead>
     <label/>
     <ompThreads>-1</ompThreads>
     <functors>
      <item class="Bo1_Sphere_Aabb" id="5">
       <label/>
       <aabbEnlargeFactor>-1</aabbEnlargeFactor>
      </item>
      <item class="Bo1_Wall_Aabb" id="6">
       <label/>
      </item>
     </functors>
     <activated>1</activated>
     <sweepDist>0</sweepDist>
     <minSweepDistFactor>0.20000000000000001</minSweepDistFactor>
     <targetInterv>-1</targetInterv>
     <updatingDispFactor>-1</updatingDispFactor>
    </boundDispatcher>
    <avoidSelfInteractionMask>0</avoidSelfInteractionMask>
    <sortAxis>0</sortAxis>
    <sortThenCollide>0</sortThenCollide>
    <targetInterv>100</targetInterv>
    <updatingDispFactor>-1</updatingDispFactor>
    <verletDist>-0.5</verletDist>
    <minSweepDistFactor>0.10000000000000001</minSweepDistFactor>
    <doSort>0</doSort>
    <keepListsShort>0</keepListsShort>
    <smartInsertErase>0</smartInsertErase>
    <allowBiggerThanPeriod>0</allowBiggerThanPeriod>
    <lastBodyCount>-1</lastBodyCount>
    <effectiveVerletDist>-1</effectiveVerletDist>
    <overlapTolerance>9.9999999999999995e-08</overlapTolerance>
   </item>
   <item class="InteractionLoop" id="7">
    <dead>0</dead>
    <label/>
    <ompThreads>-1</ompThreads>
    <geomDispatcher class="IGeomDispatcher" id="8">
     <dead>0</dead>
     <label/>
     <ompThreads>-1</ompThreads>
     <functors>
      <item class="Ig2_Sphere_Sphere_ScGeom" id="9">
       <label/>
       <interactionDetectionFactor>1</interactionDetectionFactor>
       <avoidGranularRatcheting>1</avoidGranularRatcheting>
      </item>
      <item class="Ig2_Wall_Sphere_ScGeom" id="10">
       <label/>
       <hertzian>0</hertzian>
       <noRatch>1</noRatch>
      </item>
     </functors>
    </geomDispatcher>
    <physDispatcher class="IPhysDispatcher" id="11">
     <dead>0</dead>
     <label/>
     <ompThreads>-1</ompThreads>
     <functors>
      <item class="Ip2_FrictMat_FrictMat_FrictPhys" id="12">
       <label/>
       <frictAngle null="1"/>
       <kn null="1"/>
       <ks null="1"/>
      </item>
     </functors>
    </physDispatcher>
    <lawDispatcher class="LawDispatcher" id="13">
     <dead>0</dead>
     <label/>
     <ompThreads>-1</ompThreads>
     <functors>
      <item class="Law2_ScGeom_FrictPhys_CundallStrack" id="14">
       <label/>
       <neverErase>0</neverErase>
       <sphericalBodies>1</sphericalBodies>
       <traceEnergy>0</traceEnergy>
       <plasticDissipationValue>0</plasticDissipationValue>
      </item>
     </functors>
    </lawDispatcher>
    <callbacks/>
    <loopOnSortedInteractions>0</loopOnSortedInteractions>
   </item>
   <item class="NewtonIntegrator" id="15">
    <dead>0</dead>
    <label>newton</label>
    <ompThreads>-1</ompThreads>
    <damping>0.25</damping>
    <gravity>0 0 -10</gravity>
    <exactAsphericalRot>1</exactAsphericalRot>
    <prevVelGrad>0 0 0 0 0 0 0 0 0</prevVelGrad>
    <mask>-1</mask>
    <densityScaling>0</densityScaling>
    <kinSplit>0</kinSplit>
    <dampGravity>1</dampGravity>
    <warnNoForceReset>1</warnNoForceReset>
   </item>
  </engines>
  <materials>
   <item class="FrictMat" id="16">
    <id>0</id>
    <label>grains</label>
    <density>2500</density>
    <young>1250000</young>
    <poisson>0.25</poisson>
    <frictionAngle>0.5</frictionAngle>
   </item>
  </materials>
  <bodies class="BodyContainer" id="17">
   <body>
    <item class="Body" id="18">
     <id>0</id>
     <groupMask>1</groupMask>
     <flags>1</flags>
     <material ref="16"/>
     <state class="State" id="19">
      <pos>0 0 0</pos>
      <ori>1 0 0 0</ori>
      <vel>0 0 0</vel>
      <mass>0</mass>
      <angVel>0 0 0</angVel>
      <angMom>0 0 0</angMom>
      <inertia>0 0 0</inertia>
      <refPos>0 0 0</refPos>
      <refOri>1 0 0 0</refOri>
      <blockedDOFs>xyzXYZ</blockedDOFs>
      <isDamped>1</isDamped>
      <densityScaling>-1</densityScaling>
     </state>
     <shape class="Wall" id="20">
      <color>0.62286018804013865 0.83692774250897417 0.5315609876984313</color>
      <wire>0</wire>
      <highlight>0</highlight>
      <sense>0</sense>
      <axis>2</axis>
     </shape>
     <bound class="Aabb" id="21">
      <lastUpdateIter>0</lastUpdateIter>
      <refPos>nan nan nan</refPos>
      <sweepLength>0</sweepLength>
      <color>0 1 0</color>
      <min>nan nan nan</min>
      <max>nan nan nan</max>
     </bound>
     <clumpId>-1</clumpId>
     <chain>-1</chain>
     <iterBorn>0</iterBorn>
     <timeBorn>0</timeBorn>
    </item>
    <item class="Body" id="22">
     <id>1</id>
     <groupMask>1</groupMask>
     <flags>1</flags>
     <material ref="16"/>
     <state class="State" id="23">
      <pos>0 0.5 0.125</pos>
      <ori>1 0 0 0</ori>
      <vel>1 -2 0</vel>
      <mass>20.453077171808548</mass>
      <angVel>0 0 0</angVel>
      <angMom>0 0 0</angMom>
      <inertia>0.12783173232380343 0.12783173232380343 0.12783173232380343</inertia>
      <refPos>0 0.5 0.125</refPos>
      <refOri>1 0 0 0</refOri>
      <blockedDOFs/>
      <isDamped>1</isDamped>
      <densityScaling>-1</densityScaling>
     </state>
     <shape class="Sphere" id="24">
      <color>0.98809287811976709 0.81006441754202663 0.68045637219885757</color>
      <wire>0</wire>
      <highlight>0</highlight>
      <radius>0.125</radius>
     </shape>
     <bound class="Aabb" id="25">
      <lastUpdateIter>0</lastUpdateIter>
      <refPos>nan nan nan</refPos>
      <sweepLength>0</sweepLength>
      <color>0 1 0</color>
      <min>nan nan nan</min>
      <max>nan nan nan</max>
     </bound>
     <clumpId>-1</clumpId>
     <chain>-1</chain>
     <iterBorn>0</iterBorn>
     <timeBorn>0</timeBorn>
    </item>
    <item class="Body" id="26">
     <id>2</id>
     <groupMask>1</groupMask>
     <flags>1</flags>
     <material ref="16"/>
     <state class="State" id="27">
      <pos>0.25 0.5 0.125</pos>
      <ori>1 0 0 0</ori>
      <vel>1 -2 0.5</vel>
      <mass>20.453077171808548</mass>
      <angVel>0 0 0</angVel>
      <angMom>0 0 0</angMom>
      <inertia>0.12783173232380343 0.12783173232380343 0.12783173232380343</inertia>
      <refPos>0.25 0.5 0.125</refPos>
      <refOri>1 0 0 0</refOri>
      <blockedDOFs/>
      <isDamped>1</isDamped>
      <densityScaling>-1</densityScaling>
     </state>
     <shape class="Sphere" id="28">
      <color>0.61433477303165551 0.75933637220073658 0.068202813796440442</color>
      <wire>0</wire>
      <highlight>0</highlight>
      <radius>0.125</radius>
     </shape>
     <bound class="Aabb" id="29">
      <lastUpdateIter>0</lastUpdateIter>
      <refPos>nan nan nan</refPos>
      <sweepLength>0</sweepLength>
      <color>0 1 0</color>
      <min>nan nan nan</min>
      <max>nan nan nan</max>
     </bound>
     <clumpId>-1</clumpId>
     <chain>-1</chain>
     <iterBorn>0</iterBorn>
     <timeBorn>0</timeBorn>
    </item>
    <item class="Body" id="30">
     <id>3</id>
     <groupMask>1</groupMask>
     <flags>1</flags>
     <material ref="16"/>
     <state class="State" id="31">
      <pos>0.5 0.5 0.125</pos>
      <ori>1 0 0 0</ori>
      <vel>1 -2 1</vel>
      <mass>20.453077171808548</mass>
      <angVel>0 0 0</angVel>
      <angMom>0 0 0</angMom>
      <inertia>0.12783173232380343 0.12783173232380343 0.12783173232380343</inertia>
      <refPos>0.5 0.5 0.125</refPos>
      <refOri>1 0 0 0</refOri>
      <blockedDOFs/>
      <isDamped>1</isDamped>
      <densityScaling>-1</densityScaling>
     </state>
     <shape class="Sphere" id="32">
      <color>0.64159414063273679 0.12562720107486036 0.82788458915986196</color>
      <wire>0</wire>
      <highlight>0</highlight>
      <radius>0.125</radius>
     </shape>
     <bound class="Aabb" id="33">
      <lastUpdateIter>0</lastUpdateIter>
      <refPos>nan nan nan</refPos>
      <sweepLength>0</sweepLength>
      <color>0 1 0</color>
      <min>nan nan nan</min>
      <max>nan nan nan</max>
     </bound>
     <clumpId>-1</clumpId>
     <chain>-1</chain>
     <iterBorn>0</iterBorn>
     <timeBorn>0</timeBorn>
    </item>
   </body>
  </bodies>
  <interactions class="InteractionContainer" id="34">
   <interaction/>
   <serializeSorted>0</serializeSorted>
  </interactions>
  <energy class="EnergyTracker" id="35">
   <names/>
   <energies/>
   <resetStep/>
  </energy>
  <miscParams/>
  <permForces/>
  <permTorques/>
 </object>
</yade>
