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
    Foam::unresolvedCoupling::dragModels::DiFelice

Description
    Di Felice (1994) drag: the single-particle drag at the superficial slip
    alpha (u - v), corrected for the neighbours by alpha^-chi:
    \f[
        \beta = \frac{1}{2} C_d \rho A \alpha^{2 - \chi} |u - v|, \quad
        C_d = \left(0.63 + \frac{4.8}{\sqrt{Re}}\right)^2, \quad
        \chi = 3.7 - 0.65 \exp\left(-\frac{(1.5 - \log_{10} Re)^2}{2}\right)
    \f]
    with Re = alpha |u - v| d / nu and A = pi d^2/4. C_d |u - v| is evaluated
    as (0.63 sqrt|u - v| + 4.8 sqrt(nu/(alpha d)))^2, finite at zero slip.
    The isolated-sphere law (Dallavalle's C_d) is 4 % below Stokes drag as
    Re -> 0 (23.04/Re against 24/Re).

    \verbatim
        drag    DiFelice;
    \endverbatim

SourceFiles
    DiFelice.C

\*---------------------------------------------------------------------------*/

#ifndef unresolvedCoupling_dragModels_DiFelice_H
#define unresolvedCoupling_dragModels_DiFelice_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{
namespace dragModels
{

/*---------------------------------------------------------------------------*\
                           Class DiFelice Declaration
\*---------------------------------------------------------------------------*/

class DiFelice
:
    public dragModel
{
public:

    //- Runtime type information
    TypeName("DiFelice");


    // Constructors

        //- Construct from the model's dictionary and the fluid properties
        DiFelice(const dictionary& dict, const scalar rho, const scalar nu);


    //- Destructor
    virtual ~DiFelice() = default;


    // Member Functions

        //- Drag coefficient [kg/s]
        virtual scalar beta
        (
            const scalar alpha,
            const scalar magUr,
            const scalar d
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace unresolvedCoupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
