description: |-
  Hydrogen-air kinetics: the H2/O2 mechanism of M. P. Burke, M. Chaos, Y. Ju, F. L. Dryer and
  S. J. Klippenstein, "Comprehensive H2/O2 kinetic model for high-pressure combustion",
  International Journal of Chemical Kinetics 44 (2012) 444-474, doi:10.1002/kin.20603
  (the authors' CHEMKIN file, version 6-10-2011, with N2 as the main bath gas), with N2 inert.

  Transcribed for mhdscram from the published rate parameters, with these changes:
  - The mechanism's 27 reactions less the four written for argon and helium colliders
    (H2 + AR/HE = H + H + AR/HE, O + O + AR/HE = O2 + AR/HE): the air here is N2 and O2 only.
    The collision efficiencies of AR, HE, CO and CO2 are left out for the same reason
    (species absent). 23 reactions remain, in the paper's order.
  - H + O2 (+M) = HO2 (+M) is the block the authors give for N2 as the main bath gas.
  - Thermochemistry: the species carry the NASA 7-coefficient polynomials of the project's
    mhdscram/data/nasa_species.yaml (McBride, Gordon and Reno, NASA TM-4513, as Cantera's
    nasa_gas.yaml carries them, standard pressure 1 bar), not the mechanism's own
    thermo file, so that the reverse rates (from equilibrium constants) and the long-time
    state are those of mhdscram's own equilibrium. mhdscram.gas.kinetics reads the
    reactions from this file and the thermo from nasa_species.yaml (a test checks that
    the two agree to the last digit); Cantera can load this file as it is.
  - No thermal NO: N2 is inert (no N or NO species).
  Units are the CHEMKIN file's: cm, mol, s, cal/mol.

units: {length: cm, quantity: mol, activation-energy: cal/mol}

phases:
- name: gas
  thermo: ideal-gas
  elements: [H, O, N]
  species: [H2, O2, N2, H2O, OH, H, O, HO2, H2O2]
  kinetics: gas
  reactions: all
  state: {T: 300.0, P: 1 atm}

species:
- name: H2
  composition: {H: 2}
  thermo:
    model: NASA7
    reference-pressure: 1.0e+05
    temperature-ranges: [200.0, 1000.0, 6000.0]
    data:
    - [2.34433112, 0.00798052075, -1.9478151e-05, 2.01572094e-08, -7.37611761e-12, -917.935173, 0.683010238]
    - [2.93286579, 0.000826607967, -1.46402335e-07, 1.54100359e-11, -6.88804432e-16, -813.065597, -1.02432887]
- name: O2
  composition: {O: 2}
  thermo:
    model: NASA7
    reference-pressure: 1.0e+05
    temperature-ranges: [200.0, 1000.0, 6000.0]
    data:
    - [3.78245636, -0.00299673415, 9.847302e-06, -9.68129508e-09, 3.24372836e-12, -1063.94356, 3.65767573]
    - [3.66096083, 0.000656365523, -1.41149485e-07, 2.05797658e-11, -1.29913248e-15, -1215.97725, 3.41536184]
- name: N2
  composition: {N: 2}
  thermo:
    model: NASA7
    reference-pressure: 1.0e+05
    temperature-ranges: [200.0, 1000.0, 6000.0]
    data:
    - [3.53100528, -0.000123660987, -5.02999437e-07, 2.43530612e-09, -1.40881235e-12, -1046.97628, 2.96747468]
    - [2.95257626, 0.00139690057, -4.92631691e-07, 7.86010367e-11, -4.60755321e-15, -923.948645, 5.87189252]
- name: H2O
  composition: {H: 2, O: 1}
  thermo:
    model: NASA7
    reference-pressure: 1.0e+05
    temperature-ranges: [200.0, 1000.0, 6000.0]
    data:
    - [4.19864056, -0.0020364341, 6.52040211e-06, -5.48797062e-09, 1.77197817e-12, -30293.7267, -0.849032208]
    - [2.67703787, 0.00297318329, -7.7376969e-07, 9.44336689e-11, -4.26900959e-15, -29885.8938, 6.88255571]
- name: OH
  composition: {H: 1, O: 1}
  thermo:
    model: NASA7
    reference-pressure: 1.0e+05
    temperature-ranges: [200.0, 1000.0, 6000.0]
    data:
    - [3.99201543, -0.00240131752, 4.61793841e-06, -3.88113333e-09, 1.3641147e-12, 3615.08056, -0.103925458]
    - [2.83864607, 0.00110725586, -2.93914978e-07, 4.20524247e-11, -2.42169092e-15, 3943.95852, 5.84452662]
- name: H
  composition: {H: 1}
  thermo:
    model: NASA7
    reference-pressure: 1.0e+05
    temperature-ranges: [200.0, 1000.0, 6000.0]
    data:
    - [2.5, 0.0, 0.0, 0.0, 0.0, 25473.6599, -0.446682853]
    - [2.50000286, -5.65334214e-09, 3.63251723e-12, -9.1994972e-16, 7.95260746e-20, 25473.6589, -0.446698494]
- name: O
  composition: {O: 1}
  thermo:
    model: NASA7
    reference-pressure: 1.0e+05
    temperature-ranges: [200.0, 1000.0, 6000.0]
    data:
    - [3.1682671, -0.00327931884, 6.64306396e-06, -6.12806624e-09, 2.11265971e-12, 29122.2592, 2.05193346]
    - [2.54363697, -2.73162486e-05, -4.1902952e-09, 4.95481845e-12, -4.79553694e-16, 29226.012, 4.92229457]
- name: HO2
  composition: {H: 1, O: 2}
  thermo:
    model: NASA7
    reference-pressure: 1.0e+05
    temperature-ranges: [200.0, 1000.0, 6000.0]
    data:
    - [4.30179801, -0.00474912051, 2.11582891e-05, -2.42763894e-08, 9.29225124e-12, 294.80804, 3.71666245]
    - [4.17228728, 0.00188117647, -3.46277408e-07, 1.94657853e-11, 1.76254294e-16, 61.8102964, 2.95767746]
- name: H2O2
  composition: {H: 2, O: 2}
  thermo:
    model: NASA7
    reference-pressure: 1.0e+05
    temperature-ranges: [200.0, 1000.0, 6000.0]
    data:
    - [4.27611269, -0.000542822417, 1.67335701e-05, -2.15770813e-08, 8.62454363e-12, -17754.2989, 3.43505074]
    - [4.57333537, 0.0040498407, -1.29479479e-06, 1.9728171e-10, -1.13402846e-14, -18054.8121, 0.704278488]

reactions:
# H2-O2 chain reactions
- equation: H + O2 <=> O + OH  # Hong et al., Proc. Combust. Inst. 33 (2011) 309
  rate-constant: {A: 1.04e+14, b: 0.0, Ea: 1.5286e+04}
- equation: O + H2 <=> H + OH  # Baulch et al., J. Phys. Chem. Ref. Data 21 (1992) 411
  rate-constant: {A: 3.818e+12, b: 0.0, Ea: 7948.0}
  duplicate: true
- equation: O + H2 <=> H + OH
  rate-constant: {A: 8.792e+14, b: 0.0, Ea: 1.917e+04}
  duplicate: true
- equation: H2 + OH <=> H2O + H  # Michael and Sutherland, J. Phys. Chem. 92 (1988) 3853
  rate-constant: {A: 2.16e+08, b: 1.51, Ea: 3430.0}
- equation: 2 OH <=> O + H2O  # Baulch et al. (1992)
  rate-constant: {A: 3.34e+04, b: 2.42, Ea: -1930.0}
# H2-O2 dissociation and recombination reactions
- equation: H2 + M <=> 2 H + M  # Tsang and Hampson, J. Phys. Chem. Ref. Data 15 (1986) 1087
  type: three-body
  rate-constant: {A: 4.577e+19, b: -1.4, Ea: 1.0438e+05}
  efficiencies: {H2: 2.5, H2O: 12.0}
- equation: 2 O + M <=> O2 + M  # Tsang and Hampson (1986)
  type: three-body
  rate-constant: {A: 6.165e+15, b: -0.5, Ea: 0.0}
  efficiencies: {H2: 2.5, H2O: 12.0}
- equation: O + H + M <=> OH + M  # Tsang and Hampson (1986)
  type: three-body
  rate-constant: {A: 4.714e+18, b: -1.0, Ea: 0.0}
  efficiencies: {H2: 2.5, H2O: 12.0}
- equation: H2O + M <=> H + OH + M  # Srinivasan and Michael, Int. J. Chem. Kinet. 38 (2006)
  type: three-body
  rate-constant: {A: 6.064e+27, b: -3.322, Ea: 1.2079e+05}
  efficiencies: {H2: 3.0, H2O: 0.0, N2: 2.0, O2: 1.5}
- equation: 2 H2O <=> H + OH + H2O  # Srinivasan and Michael (2006)
  rate-constant: {A: 1.006e+26, b: -2.44, Ea: 1.2018e+05}
# Formation and consumption of HO2
- equation: H + O2 (+M) <=> HO2 (+M)  # Troe (2000), Michael et al. (2002), Fernandes et al. (2008)
  type: falloff
  low-P-rate-constant: {A: 6.366e+20, b: -1.72, Ea: 524.8}
  high-P-rate-constant: {A: 4.65084e+12, b: 0.44, Ea: 0.0}
  Troe: {A: 0.5, T3: 1.0e-30, T1: 1.0e+30}
  efficiencies: {H2: 2.0, H2O: 14.0, O2: 0.78}
- equation: HO2 + H <=> H2 + O2  # Michael et al., Proc. Combust. Inst. 28 (2000) 1471, x 0.75
  rate-constant: {A: 2.75e+06, b: 2.09, Ea: -1451.0}
- equation: HO2 + H <=> 2 OH  # Mueller et al., Int. J. Chem. Kinet. 31 (1999) 113
  rate-constant: {A: 7.079e+13, b: 0.0, Ea: 295.0}
- equation: HO2 + O <=> O2 + OH  # Fernandez-Ramos and Varandas (2002), x 0.60
  rate-constant: {A: 2.85e+10, b: 1.0, Ea: -723.93}
- equation: HO2 + OH <=> H2O + O2  # Keyser, J. Phys. Chem. 92 (1988) 1193
  rate-constant: {A: 2.89e+13, b: 0.0, Ea: -497.0}
# Formation and consumption of H2O2
- equation: 2 HO2 <=> H2O2 + O2  # Hippler et al., J. Chem. Phys. 93 (1990) 1755
  rate-constant: {A: 4.2e+14, b: 0.0, Ea: 1.1982e+04}
  duplicate: true
- equation: 2 HO2 <=> H2O2 + O2
  rate-constant: {A: 1.3e+11, b: 0.0, Ea: -1629.3}
  duplicate: true
- equation: H2O2 (+M) <=> 2 OH (+M)  # Troe, Combust. Flame 158 (2011) 594
  type: falloff
  low-P-rate-constant: {A: 2.49e+24, b: -2.3, Ea: 4.8749e+04}
  high-P-rate-constant: {A: 2.0e+12, b: 0.9, Ea: 4.8749e+04}
  Troe: {A: 0.43, T3: 1.0e-30, T1: 1.0e+30}
  efficiencies: {H2O: 7.5, N2: 1.5, O2: 1.2, H2O2: 7.7, H2: 3.7}
- equation: H2O2 + H <=> H2O + OH  # Tsang and Hampson (1986)
  rate-constant: {A: 2.41e+13, b: 0.0, Ea: 3970.0}
- equation: H2O2 + H <=> HO2 + H2
  rate-constant: {A: 4.82e+13, b: 0.0, Ea: 7950.0}
- equation: H2O2 + O <=> OH + HO2
  rate-constant: {A: 9.55e+06, b: 2.0, Ea: 3970.0}
- equation: H2O2 + OH <=> HO2 + H2O  # Hong et al., J. Phys. Chem. A 114 (2010) 5718
  rate-constant: {A: 1.74e+12, b: 0.0, Ea: 318.0}
  duplicate: true
- equation: H2O2 + OH <=> HO2 + H2O
  rate-constant: {A: 7.59e+13, b: 0.0, Ea: 7270.0}
  duplicate: true
