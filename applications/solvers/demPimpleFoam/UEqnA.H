// Solve the momentum equation of the unresolved coupling, CFDEMcoupling's
// "Model A" (src/demCoupling/demCouplingModels/unresolved/unresolved.H):
//
//     d(alpha U)/dt + div(alphaPhi U) - div(alpha nuEff dev2-form grad U)
//   + Ksl U  =  -alpha grad(p) + KslUs + fvOptions
//
// with the void fraction alpha, the interstitial velocity U, the face flux
// phi of U and alphaPhi = alpha_f phi. The stress term is the
// linear-viscous divDevReff of pimpleFoam with nuEff replaced by
// alpha nuEff; Ksl U (drag, implicit) and KslUs come from the particles.

const volScalarField& alpha = coupling.unresolvedModel().voidFraction();
const volScalarField& Ksl = coupling.unresolvedModel().Ksl();
const volVectorField& KslUs = coupling.unresolvedModel().KslUs();

surfaceScalarField alphaPhi("alphaPhi", fvc::interpolate(alpha)*phi);
volScalarField alphaNuEff("alphaNuEff", alpha*turbulence->nuEff());

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(alpha, U) + fvm::div(alphaPhi, U)
  - fvm::laplacian(alphaNuEff, U)
  - fvc::div(alphaNuEff*dev2(T(fvc::grad(U))))
  + fvm::Sp(Ksl, U)
 ==
    KslUs
  + fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve(UEqn == -alpha*fvc::grad(p));

    fvOptions.correct(U);
}
