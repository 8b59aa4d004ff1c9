/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 clamfoam project
-------------------------------------------------------------------------------
License
    This file is part of clamfoam, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

Class
    Foam::demCouplingModels::unresolved

Description
    Unresolved (volume-averaged) coupling for particles smaller than the
    fluid cells, in the form of CFDEMcoupling's "Model A": the fluid solves
    for the interstitial velocity U in the void fraction alpha left by the
    particles,
    \f[
        \frac{\partial \alpha}{\partial t} + \nabla \cdot (\alpha U) = 0
    \f]
    \f[
        \frac{\partial (\alpha U)}{\partial t} + \nabla \cdot (\alpha U U)
      - \nabla \cdot (\alpha \tau)
      = -\alpha \nabla p - K_{sl} (U - U_s)
    \f]
    (kinematic p and tau, tau = -R_eff of the turbulence model), and each
    particle gets
    \f[
        F_i = \beta_i (\bar U_i - v_i) + \sum_k F_{k,i}
    \f]
    the drag of the selected drag law (unresolvedCoupling::dragModel) plus
    the listed forces (unresolvedCoupling::particleForce: pressureGradient
    -rho V_p grad p, viscous rho V_p div tau, archimedes -rho V_p g).

    Void fraction and exchange. A void fraction model
    (unresolvedCoupling::voidFractionModel: centre, divided) splits every
    particle into sub-volumes with weights w_ik; the cell c(k) of each
    sub-volume receives its volume and its share of the exchange:
    \f[
        \alpha_c = 1 - \frac{1}{V_c}\sum_{i,k \in c} w_{ik} V_i, \quad
        K_{sl,c} = \frac{1}{\rho V_c}\sum_{i,k \in c} w_{ik} \beta_i, \quad
        (K_{sl} U_s)_c = \frac{1}{\rho V_c}\sum_{i,k \in c} w_{ik} \beta_i v_i
    \f]
    and the fluid at a particle is interpolated with the same weights,
    \f$ \bar U_i = \sum_k w_{ik} U_{c(k)} \f$ (likewise alpha, grad p,
    div tau). Hence the momentum the fluid loses, sum_c rho V_c (K_sl U -
    K_sl U_s)_c, equals the drag the particles gain, sum_i beta_i (U_i -
    v_i), to round-off; the log and particleLoads.dat (column forceDefect) show
    the relative difference every step.

    Implicit momentum coupling and the order of a step (demPimpleFoam):
    1. prepare() at the start of the step: the particles (DEM at t^n) are
       located, alpha, beta_i (from U^n and v^n), K_sl and K_sl U_s are
       computed. alpha's old time is alpha of the previous step;
    2. the PIMPLE loop solves with -K_sl U implicit (fvm::Sp);
    3. setLoads() after it: F_i = beta_i (U_i^{n+1} - v_i^n) + forces, with
       the beta_i, v_i and weights of step 1, so the exchange balances
       exactly; the DEM then advances to t^{n+1} under F_i.
    Particles outside this processor's mesh contribute nothing here; the
    per-particle sums are added over the processors, so every processor
    sets the same loads on its copy of the DEM. A sub-volume whose point
    lies on a processor boundary is found on both sides; the lower
    processor keeps it, so it counts once, as in a serial run. Particles outside the whole
    fluid mesh get no fluid force (counted in the log).

    With \c momentumCoupling \c explicit the drag is instead evaluated once,
    in step 1, with U^n, and the fluid gets it as an explicit source
    (K_sl = 0, K_sl U_s = -sum w_ik beta_i (U_i^n - v_i)/(rho V_c)); the
    particles get the same drag in step 3, so the balance is exact as well.
    Explicit exchange is simpler but limits the fluid step to about the
    particle relaxation time rho_p d^2/(18 mu); implicit has no such limit
    on the fluid side.

    With \c coupling \c oneWay the fluid does not see the particles (alpha
    = 1 and K_sl = 0 in its equations; demPimpleFoam is then pimpleFoam),
    the particles still feel the fluid. The computed void fraction is
    written either way (field \c voidfraction) and enters the drag laws.

    Every step postProcessing/demCoupling/\<start\>/particles.dat gets the
    particles in the fluid, their mean velocity at the start of the step,
    the total drag and total fluid force on them, the smallest void
    fraction and the momentum defect of the exchange.

    The void fraction written at a time is the one the step ending at that
    time used (of the particles at the start of the step); a restart reads
    it back, so that alpha's time derivative continues exactly. Where alpha
    would fall below \c alphaMin it is clipped, with a warning.

Usage
    In constant/demCouplingProperties (no clamModel or holder needed):
    \verbatim
        demCase     "constant/dem/bed.yaml";
        holder      { type none; }      // or fixedParticles with a 'fixed'
                                        // column: the bed's reaction
        mode        unresolved;
        unresolvedCoeffs
        {
            rho             1000;       // fluid density [kg/m3]
            coupling        twoWay;     // twoWay | oneWay
            momentumCoupling implicit;  // implicit | explicit
            voidFraction    divided;    // centre | divided
            dividedCoeffs   { divisions 4; }
            drag            Gidaspow;   // DiFelice | Gidaspow | KochHill
            forces          (pressureGradient viscous archimedes);
            alphaMin        0.2;
        }
    \endverbatim
    nu is the transportProperties' (Newtonian). The solver needs the schemes
    div(alphaPhi,U), div((alphaNuEff*dev2(T(grad(U))))) and
    laplacian(alphaNuEff,U) (or defaults) when the coupling is twoWay.

    \table
        Property     | Description                          | Required | Default
        rho          | fluid density [kg/m3]                | yes |
        coupling     | twoWay or oneWay                     | no  | twoWay
        momentumCoupling | implicit or explicit             | no  | implicit
        voidFraction | void fraction model                  | no  | divided
        drag         | drag law                             | yes |
        forces       | further particle forces              | no  | (pressureGradient viscous archimedes)
        alphaMin     | smallest void fraction, (0, 1)       | no  | 0.1
        U, p         | field names                          | no  | U, p
    \endtable

SourceFiles
    unresolved.C

\*---------------------------------------------------------------------------*/

#ifndef demCouplingModels_unresolved_H
#define demCouplingModels_unresolved_H

#include "demCouplingModel.H"
#include "volFields.H"
#include "meshSearch.H"
#include "OFstream.H"
#include "PtrList.H"
#include "DynamicList.H"
#include "voidFractionModel.H"
#include "dragModel.H"
#include "particleForce.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace demCouplingModels
{

/*---------------------------------------------------------------------------*\
                         Class unresolved Declaration
\*---------------------------------------------------------------------------*/

class unresolved
:
    public demCouplingModel
{
    // Private Data

        //- Fluid density [kg/m3] and kinematic viscosity [m2/s]
        scalar rho_;
        scalar nu_;

        //- The fluid sees the particles (alpha, K_sl in its equations)
        bool twoWay_;

        //- Drag exchange explicit (K_sl = 0, all drag in K_sl U_s)
        bool explicit_;

        //- Smallest void fraction
        scalar alphaMin_;

        //- Field names
        word UName_;
        word pName_;

        //- Sub-models
        autoPtr<unresolvedCoupling::voidFractionModel> voidFraction_;
        autoPtr<unresolvedCoupling::dragModel> drag_;
        PtrList<unresolvedCoupling::particleForce> forces_;
        bool needDivTau_;

        //- Gravity of the DEM [m/s2]
        vector g_;

        //- Cell search (octree, and walks from the last cell)
        meshSearch search_;

        //- The void fraction, the implicit exchange coefficient K_sl [1/s]
        //  and the explicit part K_sl U_s [m/s2] of the fluid equations
        volScalarField alpha_;
        volScalarField Ksl_;
        volVectorField KslUs_;

        //- The particles (DEM storage order) at the last prepare()
        std::vector<double> x_, v_, r_;

        //- Cell of each particle centre on this processor (-1: elsewhere)
        labelList cell_;

        //- Sub-volumes on this processor: of particle i the entries
        //  subStart_[i] .. subStart_[i+1]-1 of subCell_, subWeight_
        labelList subStart_;
        DynamicList<label> subCell_;
        DynamicList<scalar> subWeight_;

        //- Scratch of locate(): the cell of sub-volume k of particle i on
        //  this processor at nOffsets*i + k (-1: elsewhere), and in
        //  parallel the lowest processor that holds it
        labelList subCand_;
        labelList subOwner_;

        //- Drag coefficient of each particle [kg/s] (from prepare())
        scalarList beta_;

        //- Per particle sums of the fluid (11 each: U, alpha, grad p,
        //  div tau, weight), added over processors
        scalarList fluid_;

        //- The particle forces [N], 3 per particle
        std::vector<double> force_;

        //- Explicit exchange: the drag of each particle from prepare() [N]
        std::vector<double> drag0_;

        //- Particles outside the fluid mesh, cells clipped at alphaMin
        label nOutside_;
        label nClipped_;

        //- History file postProcessing/demCoupling/\<start\>/particles.dat
        //  (master only)
        autoPtr<OFstream> history_;


    // Private Member Functions

        //- Locate the particles' sub-volumes; the void fraction
        void locate();

        //- The fluid at the particles (fluid_), with or without grad p and
        //  div tau
        void interpolate(const bool withGradients);


public:

    //- Runtime type information
    TypeName("unresolved");


    // Constructors

        //- Construct from the coupling dictionary, the mesh and the DEM
        unresolved
        (
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh,
            clamfoam::DemBridge& dem
        );


    //- Destructor
    virtual ~unresolved() = default;


    // Member Functions

        //- Void fraction and exchange fields of the particles at the start
        //  of the step
        virtual void prepare();

        //- The particle forces from the fluid after the PIMPLE loop
        virtual void setLoads();

        //- Does the fluid see the particles?
        bool twoWay() const
        {
            return twoWay_;
        }

        //- Void fraction
        const volScalarField& voidFraction() const
        {
            return alpha_;
        }

        //- Implicit exchange coefficient [1/s]
        const volScalarField& Ksl() const
        {
            return Ksl_;
        }

        //- Explicit exchange term K_sl U_s [m/s2]
        const volVectorField& KslUs() const
        {
            return KslUs_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace demCouplingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
