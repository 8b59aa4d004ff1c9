// Pressure correction of the unresolved coupling ("Model A"): continuity
//     d(alpha)/dt + div(alpha_f phi) = 0
// with U = HbyA - rAU alpha grad(p) gives
//     laplacian(alpha_f^2 rAU_f, p) = div(alpha_f phiHbyA) + d(alpha)/dt
// and the flux phi = phiHbyA - alpha_f rAU_f snGrad(p) |Sf|.

surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
volScalarField rAU(1.0/UEqn.A());
volScalarField alphaRAU("alphaRAU", alpha*rAU);
surfaceScalarField alphaRAUf("alphaRAUf", fvc::interpolate(alphaRAU));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA)
  + alphaRAUf*fvc::ddtCorr(U, phi)
);

if (p.needReference())
{
    adjustPhi(phiHbyA, U, p);
}

if (pimple.nCorrPISO() <= 1)
{
    tUEqn.clear();
}

// Update the pressure BCs to ensure flux consistency
constrainPressure(p, U, phiHbyA, alphaRAU);

// Non-orthogonal pressure corrector loop
while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(alphaf*alphaRAUf, p)
     ==
        fvc::div(alphaf*phiHbyA) + fvc::ddt(alpha)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux()/alphaf;
    }
}

// Continuity errors of the void-fraction weighted flux
{
    const volScalarField contErr(fvc::ddt(alpha) + fvc::div(alphaf*phi));
    const scalar sumLocalContErr =
        runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value();
    const scalar globalContErr =
        runTime.deltaTValue()*contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors (void fraction) : sum local = "
        << sumLocalContErr << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr << endl;
}

// Explicitly relax pressure for momentum corrector
p.relax();

U = HbyA - alphaRAU*fvc::grad(p);
U.correctBoundaryConditions();
fvOptions.correct(U);
