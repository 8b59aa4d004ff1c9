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
    Foam::unresolvedCoupling::voidFractionModel

Description
    How a particle's volume is shared among the fluid cells (the void
    fraction models of the unresolved coupling, demCouplingModels::unresolved).

    A model splits the sphere of radius r into K pieces of equal shape,
    given as sub-volume centres x_k = x_p + r o_k (o_k in the unit ball) with
    volume fractions w_k (sum 1). The cell that contains x_k receives the
    volume w_k V_p, so that the void fraction of cell c is
    \f[
        \alpha_c = 1 - \frac{1}{V_c} \sum_p \sum_{k: x_k \in c} w_k V_p
    \f]
    The same weights interpolate the fluid to the particle (U_p = sum_k w_k
    U_c(k)) and spread its reaction back, which makes the exchange of momentum
    between fluid and particles exact (see unresolved.H).

    Models (keyword \c voidFraction of \c unresolvedCoeffs):
    - \c centre: the whole particle in the cell of its centre (K = 1);
    - \c divided: a cubic lattice of m^3 points over the particle's bounding
      cube, those inside the sphere kept with equal weights (m = 4: 32
      sub-volumes).

SourceFiles
    voidFractionModel.C

\*---------------------------------------------------------------------------*/

#ifndef unresolvedCoupling_voidFractionModel_H
#define unresolvedCoupling_voidFractionModel_H

#include "dictionary.H"
#include "wordList.H"
#include "vectorList.H"
#include "scalarList.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace unresolvedCoupling
{

/*---------------------------------------------------------------------------*\
                      Class voidFractionModel Declaration
\*---------------------------------------------------------------------------*/

class voidFractionModel
{
protected:

    // Protected Data

        //- Sub-volume centres in the unit ball (times the radius, about the
        //  particle centre)
        List<vector> offsets_;

        //- Volume fractions of the sub-volumes (sum 1)
        scalarList weights_;


public:

    //- Runtime type information
    TypeName("voidFractionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            voidFractionModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the model's dictionary
        explicit voidFractionModel(const dictionary& dict);


    // Selectors

        //- Select the model named type
        static autoPtr<voidFractionModel> New
        (
            const word& type,
            const dictionary& dict
        );


    //- Destructor
    virtual ~voidFractionModel() = default;


    // Member Functions

        //- The keywords of the model's \c \<type\>Coeffs dictionary (none
        //  by default); the coupling refuses any other one there
        virtual wordList coeffsKeywords() const
        {
            return wordList();
        }

        //- Sub-volume centres in the unit ball
        const List<vector>& offsets() const
        {
            return offsets_;
        }

        //- Their volume fractions (sum 1)
        const scalarList& weights() const
        {
            return weights_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace unresolvedCoupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
