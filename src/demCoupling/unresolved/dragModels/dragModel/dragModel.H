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
    Foam::unresolvedCoupling::dragModel

Description
    Drag laws of the unresolved coupling (demCouplingModels::unresolved).

    A drag law gives the coefficient beta [kg/s] of one sphere of diameter d
    in a fluid of density rho and kinematic viscosity nu (mu = rho nu), at
    the local void fraction alpha and slip speed |u - v|:
    \f[
        F_d = \beta (u - v)
    \f]
    u is the interstitial fluid velocity at the particle and v the particle
    velocity. The momentum exchange coefficient per unit volume of a cell
    is sum beta / V_c. Laws (keyword \c drag of \c unresolvedCoeffs),
    each in its own file, all with Re = alpha |u - v| d / nu,
    V_p = pi d^3/6 and A = pi d^2/4:
    - \c DiFelice (Di Felice 1994): beta = 1/2 C_d rho A alpha^(2 - chi)
      |u - v|, C_d = (0.63 + 4.8/sqrt(Re))^2, chi = 3.7 - 0.65
      exp(-(1.5 - log10 Re)^2/2);
    - \c Gidaspow (Gidaspow 1994): Ergun for alpha <= 0.8, Wen and Yu
      above;
    - \c KochHill (Hill, Koch and Ladd 2001, in the form of Benyahia et al.
      2006).
    All three tend to a finite beta as |u - v| -> 0.

SourceFiles
    dragModel.C

\*---------------------------------------------------------------------------*/

#ifndef unresolvedCoupling_dragModel_H
#define unresolvedCoupling_dragModel_H

#include "dictionary.H"
#include "wordList.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{

/*---------------------------------------------------------------------------*\
                          Class dragModel Declaration
\*---------------------------------------------------------------------------*/

class dragModel
{
protected:

    // Protected Data

        //- Fluid density [kg/m3]
        const scalar rho_;

        //- Fluid kinematic viscosity [m2/s]
        const scalar nu_;


public:

    //- Runtime type information
    TypeName("dragModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dragModel,
            dictionary,
            (const dictionary& dict, const scalar rho, const scalar nu),
            (dict, rho, nu)
        );


    // Constructors

        //- Construct from the model's dictionary and the fluid properties
        dragModel(const dictionary& dict, const scalar rho, const scalar nu);


    // Selectors

        //- Select the law named type
        static autoPtr<dragModel> New
        (
            const word& type,
            const dictionary& dict,
            const scalar rho,
            const scalar nu
        );


    //- Destructor
    virtual ~dragModel() = default;


    // Member Functions

        //- The keywords of the model's \c \<type\>Coeffs dictionary (none
        //  by default); the coupling refuses any other one there
        virtual wordList coeffsKeywords() const
        {
            return wordList();
        }

        //- Drag coefficient beta [kg/s] of a sphere of diameter d [m] at void
        //  fraction alpha and slip speed magUr [m/s]: F_d = beta (u - v)
        virtual scalar beta
        (
            const scalar alpha,
            const scalar magUr,
            const scalar d
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace unresolvedCoupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
