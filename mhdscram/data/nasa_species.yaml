# NASA 7-coefficient thermodynamic polynomials of the species used by mhdscram.gas.equilibrium.
#
# Source: the NASA thermodynamic database as carried by Cantera 3.2's data file nasa_gas.yaml,
# whose header cites B. J. McBride, S. Gordon and M. A. Reno, "Coefficients for Calculating
# Thermodynamic and Transport Properties of Individual Species", NASA TM-4513 (1993)
# (the 7-coefficient form of the NASA Glenn data; see also McBride, Zehe and Gordon,
# NASA/TP-2002-211556). The per-species comment repeats the database's reference code.
#
# How it was extracted: each species was read from nasa_gas.yaml with its composition,
# charge, temperature ranges and coefficient rows copied unchanged (Python repr of the
# floats, so no digit is lost); the element 'E' (electrons) of Cantera's compositions is
# written here as the charge (charge = -E); the species 'Electron' is named 'e-'; species
# with one range carry one coefficient row. Atomic weights are Cantera's element table.
#
# Form (per species, T in K, R the molar gas constant):
#   cp/R = a1 + a2 T + a3 T^2 + a4 T^3 + a5 T^4
#   h/(R T) = a1 + a2 T/2 + a3 T^2/3 + a4 T^3/4 + a5 T^4/5 + a6/T
#   s0/R = a1 ln T + a2 T + a3 T^2/2 + a4 T^3/3 + a5 T^4/4 + a7      (at P0 = 1 bar)
# Row i of 'coefficients' holds a1..a7 for temperature_ranges[i] <= T <= temperature_ranges[i+1].
# Enthalpies include the heat of formation (h = 0 for the elements' reference states at 298.15 K).
# Every species asked for is in nasa_gas.yaml (including KOH+ and CsOH+); KOH, KO, KH, KOH+, KO-,
# K2O2H2, CsOH, CsO, CsOH+, Cs2O and Cs2O2H2 are fitted for 300-5000 K only.
elements:  # atomic weights [g/mol] (Cantera's element table, IUPAC); 'E' is the electron
  H: 1.008
  O: 15.999
  N: 14.007
  K: 39.0983
  Cs: 132.90545196
  E: 0.0005485799088728283
species:
  "H2":  # nasa_gas.yaml 'H2', reference code TPIS78
    composition: {H: 2}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [2.34433112, 0.00798052075, -1.9478151e-05, 2.01572094e-08, -7.37611761e-12, -917.935173, 0.683010238]
      - [2.93286579, 0.000826607967, -1.46402335e-07, 1.54100359e-11, -6.88804432e-16, -813.065597, -1.02432887]
  "O2":  # nasa_gas.yaml 'O2', reference code TPIS89
    composition: {O: 2}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [3.78245636, -0.00299673415, 9.847302e-06, -9.68129508e-09, 3.24372836e-12, -1063.94356, 3.65767573]
      - [3.66096083, 0.000656365523, -1.41149485e-07, 2.05797658e-11, -1.29913248e-15, -1215.97725, 3.41536184]
  "N2":  # nasa_gas.yaml 'N2', reference code TPIS78
    composition: {N: 2}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [3.53100528, -0.000123660987, -5.02999437e-07, 2.43530612e-09, -1.40881235e-12, -1046.97628, 2.96747468]
      - [2.95257626, 0.00139690057, -4.92631691e-07, 7.86010367e-11, -4.60755321e-15, -923.948645, 5.87189252]
  "H2O":  # nasa_gas.yaml 'H2O', reference code L 8/89
    composition: {H: 2, O: 1}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [4.19864056, -0.0020364341, 6.52040211e-06, -5.48797062e-09, 1.77197817e-12, -30293.7267, -0.849032208]
      - [2.67703787, 0.00297318329, -7.7376969e-07, 9.44336689e-11, -4.26900959e-15, -29885.8938, 6.88255571]
  "OH":  # nasa_gas.yaml 'OH', reference code TPIS78
    composition: {H: 1, O: 1}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [3.99201543, -0.00240131752, 4.61793841e-06, -3.88113333e-09, 1.3641147e-12, 3615.08056, -0.103925458]
      - [2.83864607, 0.00110725586, -2.93914978e-07, 4.20524247e-11, -2.42169092e-15, 3943.95852, 5.84452662]
  "H":  # nasa_gas.yaml 'H', reference code L 5/93
    composition: {H: 1}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [2.5, 0.0, 0.0, 0.0, 0.0, 25473.6599, -0.446682853]
      - [2.50000286, -5.65334214e-09, 3.63251723e-12, -9.1994972e-16, 7.95260746e-20, 25473.6589, -0.446698494]
  "O":  # nasa_gas.yaml 'O', reference code L 1/90
    composition: {O: 1}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [3.1682671, -0.00327931884, 6.64306396e-06, -6.12806624e-09, 2.11265971e-12, 29122.2592, 2.05193346]
      - [2.54363697, -2.73162486e-05, -4.1902952e-09, 4.95481845e-12, -4.79553694e-16, 29226.012, 4.92229457]
  "NO":  # nasa_gas.yaml 'NO', reference code TPIS89
    composition: {N: 1, O: 1}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [4.21859896, -0.00463988124, 1.10443049e-05, -9.34055507e-09, 2.80554874e-12, 9845.09964, 2.28061001]
      - [3.26071234, 0.00119101135, -4.29122646e-07, 6.94481463e-11, -4.03295681e-15, 9921.43132, 6.36900518]
  "N":  # nasa_gas.yaml 'N', reference code L 6/88
    composition: {N: 1}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [2.5, 0.0, 0.0, 0.0, 0.0, 56104.6378, 4.19390932]
      - [2.41594293, 0.0001748906, -1.19023667e-07, 3.02262387e-11, -2.0360979e-15, 56133.7748, 4.64960986]
  "HO2":  # nasa_gas.yaml 'HO2', reference code L 5/89
    composition: {H: 1, O: 2}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [4.30179801, -0.00474912051, 2.11582891e-05, -2.42763894e-08, 9.29225124e-12, 294.80804, 3.71666245]
      - [4.17228728, 0.00188117647, -3.46277408e-07, 1.94657853e-11, 1.76254294e-16, 61.8102964, 2.95767746]
  "K":  # nasa_gas.yaml 'K', reference code L 4/93
    composition: {K: 1}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [2.50000712, -7.25113166e-08, 2.59068481e-10, -3.79460911e-13, 1.93210641e-16, 9958.80307, 5.04054517]
      - [2.26026721, 0.000562341179, -4.48551838e-07, 1.36243498e-10, -1.02926268e-14, 10034.8812, 6.31568201]
  "K+":  # nasa_gas.yaml 'K+', reference code J12/83
    composition: {K: 1}
    charge: 1
    temperature_ranges: [298.15, 6000.0]
    coefficients:
      - [2.5, 0.0, 0.0, 0.0, 0.0, 61075.1051, 4.34740449]
  "KOH":  # nasa_gas.yaml 'KOH', reference code J12/70
    composition: {H: 1, K: 1, O: 1}
    charge: 0
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [4.0733441, 0.0097217945, -1.5988804e-05, 1.2148353e-08, -3.3709342e-12, -29506.558, 2.93540136]
      - [5.6400949, 0.0012510226, -3.4984547e-07, 4.4566993e-11, -2.0870279e-15, -29698.732, -4.04365464]
  "KO":  # nasa_gas.yaml 'KO', reference code J12/67
    composition: {K: 1, O: 1}
    charge: 0
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [3.7410778, 0.0031242017, -4.8020039e-06, 3.4660605e-09, -9.3599791e-13, 7336.8714, 6.56692389]
      - [4.4244778, 0.00019936155, -3.7128837e-08, 7.13083e-12, -5.0369687e-16, 7205.2331, 3.30766849]
  "KH":  # nasa_gas.yaml 'KH', reference code J 3/63
    composition: {H: 1, K: 1}
    charge: 0
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [2.8157756, 0.003987106, -3.3410548e-06, 8.8602942e-10, 1.1402847e-13, 13805.838, 6.72517899]
      - [3.9603386, 0.00072190323, -2.6918715e-07, 5.26173e-11, -3.7872683e-15, 13501.837, 0.855345083]
  "K2":  # nasa_gas.yaml 'K2', reference code J12/83
    composition: {K: 2}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [4.50665127, -0.000435676221, 3.26618741e-06, -4.17835102e-09, 1.19618367e-12, 13528.7953, 4.37318917]
      - [6.94866371, -0.00360468319, 1.17553193e-06, -1.74220367e-10, 9.70302874e-15, 12604.4349, -9.31939051]
  "KOH+":  # nasa_gas.yaml 'KOH+', reference code J12/71
    composition: {H: 1, K: 1, O: 1}
    charge: 1
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [4.4325167, 0.0084631625, -1.4247855e-05, 1.1106625e-08, -3.1563612e-12, 58292.632, 2.87334573]
      - [5.680614, 0.0012120951, -3.3447117e-07, 4.1727932e-11, -1.8793913e-15, 58167.602, -2.55415137]
  "Cs":  # nasa_gas.yaml 'Cs', reference code L 3/93
    composition: {Cs: 1}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [2.50004554, -4.66833356e-07, 1.68005061e-09, -2.48218029e-12, 1.2771219e-15, 8455.40436, 6.87573539]
      - [2.82023315, -0.000334840327, -9.82915709e-08, 1.27564369e-10, -1.46119271e-14, 8306.39354, 5.00894042]
  "Cs+":  # nasa_gas.yaml 'Cs+', reference code J12/83
    composition: {Cs: 1}
    charge: 1
    temperature_ranges: [298.15, 6000.0]
    coefficients:
      - [2.5, 0.0, 0.0, 0.0, 0.0, 54387.3989, 6.18275756]
  "CsOH":  # nasa_gas.yaml 'CsOH', reference code J 6/71
    composition: {Cs: 1, H: 1, O: 1}
    charge: 0
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [4.5486003, 0.0079612333, -1.3326497e-05, 1.0314234e-08, -2.8973777e-12, -32810.89, 2.86187969]
      - [5.7005649, 0.0011820384, -3.1939094e-07, 3.8642917e-11, -1.6635636e-15, -32919.205, -2.11870021]
  "CsO":  # nasa_gas.yaml 'CsO', reference code J12/68
    composition: {Cs: 1, O: 1}
    charge: 0
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [3.9857419, 0.0021279251, -3.2170255e-06, 2.2764295e-09, -5.9721976e-13, 6289.894, 7.51602259]
      - [4.4660282, 0.00011563232, -5.9989187e-09, 1.3176699e-13, 5.7639745e-17, 6195.0309, 5.21454869]
  "Cs2":  # nasa_gas.yaml 'Cs2', reference code J12/83
    composition: {Cs: 2}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [4.74588225, -0.00263862819, 1.14139305e-05, -1.604305e-08, 6.56112294e-12, 11544.4856, 7.60679272]
      - [6.86645178, -0.00399014326, 1.31948084e-06, -1.63413186e-10, 6.88125908e-15, 10805.4293, -4.29749465]
  "CsOH+":  # nasa_gas.yaml 'CsOH+', reference code J12/71
    composition: {Cs: 1, H: 1, O: 1}
    charge: 1
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [4.8487158, 0.0068908346, -1.1839328e-05, 9.4335372e-09, -2.7222685e-12, 51678.167, 3.08484851]
      - [5.7292563, 0.0011571324, -3.1044431e-07, 3.7096291e-11, -1.5509463e-15, 51626.483, -0.576482218]
  "e-":  # nasa_gas.yaml 'Electron', reference code gas L10/92
    composition: {}
    charge: -1
    temperature_ranges: [200.0, 6000.0]
    coefficients:
      - [2.5, 0.0, 0.0, 0.0, 0.0, -745.375, -11.7246902]
  "OH-":  # nasa_gas.yaml 'OH-', reference code L 3/93
    composition: {H: 1, O: 1}
    charge: -1
    temperature_ranges: [298.15, 1000.0, 6000.0]
    coefficients:
      - [3.43279956, 0.00061965631, -1.89930992e-06, 2.37365946e-09, -8.55103755e-13, -18261.3086, 1.06053657]
      - [2.83405701, 0.00107058023, -2.62459398e-07, 3.08376435e-11, -1.31383862e-15, -18018.6974, 4.49464749]
  "O-":  # nasa_gas.yaml 'O-', reference code TPIS89
    composition: {O: 1}
    charge: -1
    temperature_ranges: [298.15, 1000.0, 6000.0]
    coefficients:
      - [2.90805921, -0.00169804907, 2.98069956e-06, -2.43835127e-09, 7.61229313e-13, 11413.8341, 2.80339084]
      - [2.54474868, -4.66695419e-05, 1.8491231e-08, -3.18159131e-12, 1.98962894e-16, 11482.2713, 4.52131005]
  # The species below are in no default set of mhdscram.gas.equilibrium.species_for (the issue's
  # list); they are here for extended sets (species=...) and for measuring what leaving them out costs.
  "NO+":  # nasa_gas.yaml 'NO+', reference code TPIS89
    composition: {N: 1, O: 1}
    charge: 1
    temperature_ranges: [298.15, 1000.0, 6000.0]
    coefficients:
      - [3.69301231, -0.00134229158, 2.67343395e-06, -1.02609308e-09, -6.95610492e-14, 118103.055, 3.09126698]
      - [2.94587702, 0.0014032526, -4.95503196e-07, 7.95948973e-11, -4.72076668e-15, 118244.34, 6.70644641]
  "KO-":  # nasa_gas.yaml 'KO-', reference code J12/67
    composition: {K: 1, O: 1}
    charge: -1
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [3.708366, 0.003237648, -4.96905e-06, 3.5728846e-09, -9.6080268e-13, -17818.607, 5.31662588]
      - [4.4201084, 0.00020124266, -3.9330996e-08, 7.5598511e-12, -5.3442275e-16, -17956.109, 1.92000408]
  "K2O2H2":  # nasa_gas.yaml 'K2O2H2', reference code J12/70
    composition: {H: 2, K: 2, O: 2}
    charge: 0
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [6.9190596, 0.010300703, -2.5173296e-07, -7.7450014e-09, 4.0796041e-12, -81260.548, -2.97285644]
      - [9.5097722, 0.0054167066, -1.9223532e-06, 3.1866066e-10, -2.0152508e-14, -82048.352, -16.8125059]
  "Cs2O":  # nasa_gas.yaml 'Cs2O', reference code J12/68
    composition: {Cs: 2, O: 1}
    charge: 0
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [5.7553639, 0.0049116073, -7.7072518e-06, 5.4156957e-09, -1.4080898e-12, -12946.829, 4.30015461]
      - [6.8979467, 0.00010165098, -3.8062062e-08, 6.1466393e-12, -3.5758216e-16, -13169.989, -1.16591689]
  "Cs2O2H2":  # nasa_gas.yaml 'Cs2O2H2', reference code J 6/71
    composition: {Cs: 2, H: 2, O: 2}
    charge: 0
    temperature_ranges: [300.0, 1000.0, 5000.0]
    coefficients:
      - [7.5228191, 0.0079078372, 3.5430299e-06, -1.0456328e-08, 4.8014032e-12, -85338.412, -1.90663311]
      - [9.5809362, 0.0053260509, -1.8780545e-06, 3.0925925e-10, -1.9429533e-14, -86025.839, -13.2145943]
  "H2O2":  # nasa_gas.yaml 'H2O2', reference code L 2/93 (for mhdscram.gas.kinetics' mechanism)
    composition: {H: 2, O: 2}
    charge: 0
    temperature_ranges: [200.0, 1000.0, 6000.0]
    coefficients:
      - [4.27611269, -0.000542822417, 1.67335701e-05, -2.15770813e-08, 8.62454363e-12, -17754.2989, 3.43505074]
      - [4.57333537, 0.0040498407, -1.29479479e-06, 1.9728171e-10, -1.13402846e-14, -18054.8121, 0.704278488]
