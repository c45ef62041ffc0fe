// HydroForceEngine (documentation §2.3.4 and the user's manual §4.5): a 1D vertical fluid coupled to the particles.
// The vertical (wall-normal) axis is z, the streamwise x; the fluid profile vxFluid has nCell+1 values at the nodes
// zRef + i deltaZ, the solid profiles (phiPart, vxPart, ..., averageDrag, taufsi) nCell values, one per cell
// [zRef + i deltaZ, zRef + (i+1) deltaZ] (doc/decisions.md).
#pragma once

#include "core/Scene.hpp"

#include <random>

namespace yade {

class HydroForceEngine : public PartialEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(HydroForceEngine, PartialEngine, "Engine performing a coupling of the DEM with a volume-averaged 1D fluid resolution to simulate steady uniform unidirectional fluid flow. It has been developed and used to model steady uniform gravity-driven turbulent bedload transport [Maurin2015b]_ [Maurin2016]_ [Maurin2018]_, but can be used in its current state for laminar or pressure-driven configurations.\n\nThe engine can be decomposed in three different parts: (i) It applies the fluid force on the particles imposed by the fluid velocity profiles and fluid properties, (ii) It evaluates averaged solid depth profiles necessary for the fluid force application and for the fluid resolution, (iii) It solve the volume-averaged 1D fluid momentum balance.\n\n(i) Fluid force on particles: buoyancy, drag (Dallavalle's drag coefficient with the Richardson-Zaki hindrance correction: :math:`C_d=(0.44+24/Re_p)(1-\\varphi)^{-\\gamma}`, :math:`F_d=\\frac{1}{2}C_dA\\rho^f|\\vec{v_f}-\\vec{v}|(\\vec{v_f}-\\vec{v})`, :math:`A=\\pi d^2/4`) and optionally lift (:math:`F_L=\\frac{1}{2}C_LA\\rho^f((v_f-v)^2_{top}-(v_f-v)^2_{bottom})`) and lubrication between the particles of ids; the buoyancy is :math:`-\\rho^fV^p\\vec{g}`, or its wall-normal component only with :yref:`steadyFlow<HydroForceEngine.steadyFlow>`.\n\n(ii) Averaged solid depth profiles: :yref:`averageProfile<HydroForceEngine.averageProfile>` evaluates the volume-weighted depth profiles of the particles' velocity, solid volume fraction and drag.\n\n(iii) 1D volume-averaged fluid resolution: :yref:`fluidResolution<HydroForceEngine.fluidResolution>`.\n\nThe three components can be used independently, e.g. applying a fluid force due to an imposed fluid profile or solving the fluid momentum balance for a given concentration of particles.",
	        ((Real, densFluid, 1000, 0, "Density of the fluid, by default - density of water"))
	        ((Real, viscoDyn, 1e-3, 0, "Dynamic viscosity of the fluid, by default - viscosity of water"))
	        ((Real, zRef, 0., 0, "Position of the reference point which correspond to the first value of the fluid velocity, i.e. to the ground."))
	        ((Real, deltaZ, 0, 0, "Height of the discretization cell."))
	        ((int, nCell, 1, 0, "Number of cell in the depth"))
	        ((Vector3r, gravity, (Vector3r(0, 0, -9.81)), 0, "Gravity vector"))
	        ((Real, expoRZ, 3.1, 0, "Value of the Richardson-Zaki exponent, for the drag correction due to hindrance"))
	        ((bool, lift, false, 0, "Option to activate or not the evaluation of the lift"))
	        ((Real, Cl, 0.2, 0, "Value of the lift coefficient taken from [Wiberg1985]_"))
	        ((bool, steadyFlow, true, 0, "Condition to modify the buoyancy force according to the physical difference between a fluid at rest and a steady fluid flow. For more details see [Maurin2018]_"))
	        ((bool, lubrication, false, 0, "Condition to activate the calculation of the lubrication force."))
	        ((Real, roughnessPartScale, 1e-3, 0, "Roughness length scale of the particle. In practice, the lubrication force is cut off when the two particles are at a distance roughnessPartScale."))
	        ((bool, velFluct, false, 0, "If true, activate the determination of turbulent fluid velocity fluctuation for the next time step only at the position of each particle, using a simple discrete random walk (DRW) model based on the Reynolds stresses profile (:yref:`ReynoldStresses<HydroForceEngine.ReynoldStresses>`)"))
	        ((bool, unCorrelatedFluctuations, false, 0, "Condition to generate uncorrelated fluid fluctuations. Default case represent in free-surface flows, for which the vertical and streamwise fluid velocity fluctuations are correlated (see e.g. reference book of Nezu & Nakagawa 1992, turbulence in open channel flows)."))
	        ((Real, bedElevation, 0., 0, "Elevation of the bed above which the fluid flow is turbulent and the particles undergo turbulent velocity fluctuation."))
	        ((Real, dtFluct, 0, 0, "Execution time step of the turbulent fluctuation model."))
	        ((std::vector<Real>, vxFluid, , 0, "Discretized streamwise fluid velocity depth profile at t (nCell+1 values, at the nodes zRef + i deltaZ)"))
	        ((std::vector<Real>, phiPart, , 0, "Discretized solid volume fraction depth profile. Can be taken as input parameter or evaluated directly inside the engine, calling from python the averageProfile() function"))
	        ((std::vector<Real>, vxPart, , 0, "Discretized streamwise solid velocity depth profile. Can be taken as input parameter, or evaluated directly inside the engine, calling from python the averageProfile() function"))
	        ((std::vector<Real>, vyPart, , 0, "Discretized spanwise solid velocity depth profile. Can be taken as input parameter, or evaluated directly inside the engine, calling from python the averageProfile() function"))
	        ((std::vector<Real>, vzPart, , 0, "Discretized wall-normal solid velocity depth profile. Can be taken as input parameter, or evaluated directly inside the engine, calling from python the averageProfile() function"))
	        ((std::vector<Vector3r>, vPart, , 0, "Discretized streamwise solid velocity depth profile, in x, y and z direction. Only the x direction measurement is taken into account in the 1D fluid coupling resolution. The two other can be used as output parameters. The x component can be taken as input parameter, or evaluated directly inside the engine, calling from python the averageProfile() function"))
	        ((std::vector<Real>, averageDrag, , 0, "Discretized average drag depth profile. No role in the engine, output parameter. For practical reason, it can be evaluated directly inside the engine, calling from python the averageProfile() method of the engine"))
	        ((bool, twoSize, false, 0, "Not maintained anymore. Option to activate when considering two particle size in the simulation. When activated evaluate the average solid volume fraction and drag force for the two type of particles of diameter diameterPart1 and diameterPart2 independently."))
	        ((Real, radiusPart, 0., 0, "Reference particle radius"))
	        ((Real, radiusPart1, 0., 0, "Radius of the particles of type 1. Useful only when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((Real, radiusPart2, 0., 0, "Radius of the particles of type 2. Useful only when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((std::vector<Real>, phiPart1, , 0, "Discretized solid volume fraction depth profile of particles of type 1. Evaluated when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((std::vector<Real>, phiPart2, , 0, "Discretized solid volume fraction depth profile of particles of type 2. Evaluated when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((std::vector<Real>, vxPart1, , 0, "Discretized solid streamwise velocity depth profile of particles of type 1. Evaluated when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((std::vector<Real>, vxPart2, , 0, "Discretized solid streamwise velocity depth profile of particles of type 2. Evaluated when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((std::vector<Real>, vyPart1, , 0, "Discretized solid spanwise velocity depth profile of particles of type 1. Evaluated when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((std::vector<Real>, vyPart2, , 0, "Discretized solid spanwise velocity depth profile of particles of type 2. Evaluated when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((std::vector<Real>, vzPart1, , 0, "Discretized solid wall-normal velocity depth profile of particles of type 1. Evaluated when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((std::vector<Real>, vzPart2, , 0, "Discretized solid wall-normal velocity depth profile of particles of type 2. Evaluated when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((std::vector<Real>, averageDrag1, , 0, "Discretized average drag depth profile of particles of type 1. Evaluated when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((std::vector<Real>, averageDrag2, , 0, "Discretized average drag depth profile of particles of type 2. Evaluated when :yref:`twoSize<HydroForceEngine.twoSize>` is set to True."))
	        ((bool, enableMultiClassAverage, false, 0, "Enables specific averaging for all the different particle size. Uses a lot of memory if using a lots of different particle size"))
	        ((std::vector<Real>, radiusParts, , 0, "Variables containing the number of different radius of particles in the simulation. Allow to perform class averaging by particle size."))
	        ((std::vector<Real>, multiPhiPart, , 0, "Spatial-averaged solid volume fraction for each class of particle (nCell values per class of :yref:`radiusParts<HydroForceEngine.radiusParts>`, one class after the other)."))
	        ((std::vector<Real>, multiVxPart, , 0, "Spatial-averaged velocity in x direction for each class of particle (as multiPhiPart)."))
	        ((std::vector<Real>, multiVyPart, , 0, "Spatial-averaged velocity in y direction for each class of particle (as multiPhiPart)."))
	        ((std::vector<Real>, multiVzPart, , 0, "Spatial-averaged velocity in z direction for each class of particle (as multiPhiPart)."))
	        ((std::vector<Real>, multiDragPart, , 0, "Spatial-averaged mean drag force for each class of particle (as multiPhiPart)."))
	        ((bool, pointParticleAverage, false, 0, "Evaluate the averaged with a point particle method. If False, consider the particle extent and weigth the averaged by the volume contained in each averaging cell."))
	        ((int, nbAverageT, 0, 0, "If >0, perform a time-averaging (in addition to the spatial averaging) over nbAverage steps."))
	        ((Real, vCell, 0, 0, "Volume of averaging cell"))
	        ((std::vector<Real>, taufsi, , 0, "Fluid Resolution: Create Taufsi/rhof = dragTerm/(rhof(vf-vxp)) to transmit to the fluid code"))
	        ((std::vector<Real>, ReynoldStresses, , 0, "Vector of size equal to :yref:`nCell<HydroForceEngine.nCell>` containing the Reynolds stresses as a function of the depth. ReynoldStresses(z) = $\\rho^f l_m^2 |du/dz| du/dz$, the turbulent shear stress of the mixing-length closure (what the fluid resolution computes)"))
	        ((std::vector<Real>, turbulentViscosity, , 0, "Fluid Resolution: turbulent viscocity as a function of the depth"))
	        ((std::vector<Real>, convAcc, , 0, "Convective acceleration, depth dependent"))
	        ((bool, convAccOption, false, 0, "To activate the convective acceleration option in order to account for a convective acceleration term inside the momentum balance."))
	        ((std::vector<Real>, vFluctX, , 0, "Vector associating a streamwise fluid velocity fluctuation to each particle. Fluctuation calculated in the C++ code from the discrete random walk model"))
	        ((std::vector<Real>, vFluctY, , 0, "Vector associating a spanwise fluid velocity fluctuation to each particle. Fluctuation calculated in the C++ code from the discrete random walk model"))
	        ((std::vector<Real>, vFluctZ, , 0, "Vector associating a normal fluid velocity fluctuation to each particle. Fluctuation calculated in the C++ code from the discrete random walk model"))
	        ((std::vector<Real>, fluctTime, , 0, "Vector containing the time of life of the fluctuations associated to each particles."))
	        ((Real, phiMax, 0.64, 0, "Fluid resolution: maximum solid volume fraction."))
	        ((Real, phiBed, 0.08, 0, "Turbulence modelling parameter. Associated with mixing length modelling ilm = 5."))
	        ((int, ilm, 2, 0, "Fluid resolution: type of mixing length resolution applied: 0: classical Prandtl mixing length, 1: Prandtl mixing length with free-surface effects, 2: Damp turbulence accounting for the presence of particles [Li1995]_, see [RevilBaudard2013]_ for more details."))
	        ((int, iturbu, 1, 0, "Fluid resolution: activate the turbulence resolution, 1, or not, 0"))
	        ((int, irheolf, 0, 0, "Fluid resolution: effective fluid viscosity option: 0: pure fluid viscosity, 1: Einstein viscosity."))
	        ((int, iusl, 1, 0, "Fluid resolution: option to set the boundary condition at the top of the fluid, 0: Dirichlet, fixed ($\\mathtt{u} = \\mathtt{uTop}$ en $z = \\mathtt{h}$), 1:Neumann, free-surface ($\\mathtt{du/dz} = \\mathtt{0}$ en $z = \\mathtt{h}$)."))
	        ((Real, uTop, 1., 0, "Fluid resolution: fluid velocity at the top boundary when iusl = 0"))
	        ((Real, kappa, 0.41, 0, "Fluid resolution: Von Karman constant. Can be tuned to account for the effect of particles on the fluid turbulence, see e.g. [RevilBaudard2015]_"))
	        ((int, viscousSubLayer, 0, 0, "Fluid resolution: solve the viscous sublayer close to the bottom boundary if set to 1"))
	        ((Real, dpdx, 0., 0, "pressure gradient along streamwise direction"))
	        ((bool, fluidWallFriction, false, 0, "Fluid resolution: if set to true, introduce a sink term to account for the fluid friction at the wall, see [Maurin2015]_ for details. Requires to set the width of the channel. It might slow down significantly the calculation."))
	        ((Real, channelWidth, 1., 0, "Fluid resolution: Channel width for the evaluation of the fluid wall friction inside the fluid resolution."))
	        ((Real, fluidFrictionCoef, 1., 0, "Fluid resolution: fitting coefficient for the fluid wall friction"))
	        ((bool, compatibilityOldVersion, false, 0, "Option to make HydroForceEngine compatible with former scripts. Slow down slightly the calculation and will eventually be removed.")));
	void action() override;
	bool keepsKinematics() const override { return true; }  // (forces only)

	// the documented helper methods (called from Python)
	void initialization();
	void averageProfile();
	void computeRadiusParts();
	void fluidResolution(Real tfin, Real dt);
	void turbulentFluctuation();
	void turbulentFluctuationZDep();

	// the fluid's force on one sphere (drag, lift, buoyancy; zero outside the fluid), its drag part in `drag`
	Vector3r fluidForce(const Body& b, Real radius, Vector3r* drag = nullptr) const;
	// the streamwise fluid velocity at elevation z (the profile's ends beyond it)
	Real fluidVelocityAt(Real z) const;

private:
	void checkProfiles(const char* who) const;
	void fluctuate(bool zDependent);
	std::vector<int>                   fluctLayer;  // (turbulentFluctuationZDep: the layer of each particle at its draw)
	std::mt19937_64                    rng { 12345 };
	std::vector<std::vector<Real>>     history;  // (nbAverageT: the last profiles, phi, vx, vy, vz, drag per cell)
};

}  // namespace yade
