"""Every constant of the thesis model and the physics options, in one frozen dataclass."""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from typing import Literal

from .components.models import (CHEMISTRY_MODELS, CONDUCTIVITY_MODELS, ELECTRODES,
                                ConstantConductivity, FrozenChemistry, SeededConductivity,
                                SegmentedFaraday)
from .flow.quasi1d import CHOKED_MARGIN, SonicFloor
from .gas.equilibrium import SEEDS
from .gas.fuel import Fuel
from .flow.geometry import Geometry
from .gas.thermo import ThermoOptions
from .errors import OptionError


@dataclass(frozen=True)
class EngineConfig:
    """Thesis constants (sections 3-4, appendix A) and physics options.

    Defaults reproduce the thesis. Units are SI; ``*_deg`` in degrees.

    Physics options
    ---------------
    enthalpy : {"thesis", "thermally_perfect"}
        h = Cp(T) T as in the thesis, or h = integral of Cp dT.
    formulation : {"exact", "smooth"}
        ``exact`` keeps the thesis' switches (1000 K polynomial break, wall heat
        clipped at zero, the cooling cascade's min/max) for validation;
        ``smooth`` replaces each by a smooth form whose softness is stated
        below in physical units, and floors the sonic denominator, for
        optimisation.
    cp_blend_width : float
        Width of the smooth 1000 K blend [K].
    wall_heat_softness : float
        Softness of the smooth clip of wall heat at zero, in recovery-minus-wall
        temperature [K].
    cooling_softness : float
        Softness of the smooth saturation of the coolant temperature [K].
    sonic_floor : float
        Smooth floor of Me^2 - 1 in the marching equations (smooth only).
    choked_margin : float or None
        Smooth only: the march returns NaN where Me^2 - 1 < -choked_margin (the
        flow has choked: IPOPT's line search then cuts the step back); None keeps
        the floored numbers there (used to move a choked start out of the choked
        region before the guarded solve).
    jit : bool
        Compile each marching step to C (CasADi JIT) when a C compiler is on
        PATH; results are the same, evaluations about ten times faster.

    Model slots (:mod:`mhdscram.components.models`; each default is the thesis' model)
    ---------------------------------------------------------------------------------
    conductivity_model : sigma and the Hall parameter beta at a generator station
        (``"constant"``, the default: sigma the design input, beta = mu_e B with
        ``ConstantConductivity.hall_parameter_per_tesla`` mu_e, 0 in the thesis).
    electrodes : the generator's electrode wiring, ``"segmented_faraday"`` (default:
        ideal segmented Faraday, eqs. 4.4.7 and 4.4.9), ``"continuous_faraday"`` or
        ``"hall"`` (:mod:`mhdscram.components.electrodes`).
    chemistry : ``"frozen"`` (default: complete H2 + O2/2 -> H2O at the burn rate,
        frozen composition afterwards) or ``"equilibrium"`` (shifting equilibrium through
        combustor, generator and nozzle, formation enthalpies in the energy equation, so
        it needs ``enthalpy="thermally_perfect"``; :mod:`mhdscram.gas.shifting`).
    seed : ``"K"`` (default) or ``"Cs"``: the seed element of ``conductivity_model="seeded"``
        (sigma and beta from the local plasma; the design input ``seed_mass_fraction``).
    hall_parameter_per_tesla : float or None
        The electron mobility mu_e [1/T] of the constant conductivity, beta = mu_e B
        (a finite number >= 0); sets ``conductivity_model`` to
        ``ConstantConductivity(mu_e)``. None (default): the model's own (0 in the thesis).
        Not with the seeded plasma, which computes beta from the local gas.

    Magnet (:mod:`mhdscram.components.magnet`)
    ------------------------------------------
    magnet_volume_factor : float
        Field volume over the generator channel volume (>= 1; 1: the field fills
        the channel only): ``magnet_stored_energy`` = B^2/(2 mu0) x factor x V_channel.
    magnet_specific_stored_energy : float or None
        Stored energy per kilogram of magnet w [J/kg], for ``magnet_mass`` = W / w.
        No default: no source gives one for a flight MHD magnet; without it
        ``magnet_mass`` is not computed (None) and asking for it is an error.
    """

    geometry: Geometry = field(default_factory=Geometry)
    fuel: Fuel = field(default_factory=Fuel)
    enthalpy: Literal["thesis", "thermally_perfect"] = "thesis"
    formulation: Literal["exact", "smooth"] = "exact"
    cp_blend_width: float = 50.0
    wall_heat_softness: float = 10.0
    cooling_softness: float = 5.0
    sonic_floor: float = 0.005
    choked_margin: float | None = CHOKED_MARGIN
    jit: bool = True
    conductivity_model: ConstantConductivity = field(default_factory=ConstantConductivity)
    electrodes: SegmentedFaraday = field(default_factory=SegmentedFaraday)
    chemistry: FrozenChemistry = field(default_factory=FrozenChemistry)
    seed: Literal["K", "Cs"] = "K"
    hall_parameter_per_tesla: float | None = None
    magnet_volume_factor: float = 1.0
    magnet_specific_stored_energy: float | None = None

    # combustor (section 4.3)
    combustor_friction_coefficient: float = 0.007
    combustor_wall_temperature: float = 1000.0
    burn_rate_coefficient: float = 13.3
    chemical_time: float = 1.0e-3
    # MHD generator (section 4.4)
    generator_friction_coefficient: float = 0.001
    generator_wall_temperature: float = 800.0
    # walls of both: recovery factor tau_R of eq. 4.3.24
    recovery_factor: float = 0.9
    # nozzle (section 4.6)
    nozzle_friction_coefficient: float = 0.001

    # choke rules of the thesis (sections 4.3, 4.4)
    combustor_min_mach: float = 1.1
    generator_min_mach: float = 1.02
    choke_step_deg: float = 0.2
    max_angle_deg: float = 45.0

    # marching steps (RK4)
    combustor_steps: int = 200
    generator_steps: int = 200
    nozzle_closed_steps: int = 20
    nozzle_open_steps: int = 40

    def __post_init__(self):
        if self.seed not in SEEDS:
            raise OptionError("seed", f"seed must be one of {', '.join(map(repr, SEEDS))}, "
                                      f"not {self.seed!r}")
        if self.hall_parameter_per_tesla is not None:
            object.__setattr__(self, "conductivity_model", _constant_with_mobility(
                self.conductivity_model, self.hall_parameter_per_tesla))
        if self.conductivity_model == "seeded":
            object.__setattr__(self, "conductivity_model", SeededConductivity(self.seed))
        for name, models in (("electrodes", ELECTRODES),
                             ("conductivity_model", CONDUCTIVITY_MODELS),
                             ("chemistry", CHEMISTRY_MODELS)):
            if isinstance(getattr(self, name), str):
                object.__setattr__(self, name, _model(name, getattr(self, name), models))
        if self.enthalpy not in ("thesis", "thermally_perfect"):
            raise OptionError("enthalpy", "enthalpy must be 'thesis' or 'thermally_perfect', "
                                          f"not {self.enthalpy!r}")
        if self.formulation not in ("exact", "smooth"):
            raise OptionError("formulation", "formulation must be 'exact' or 'smooth', "
                                             f"not {self.formulation!r}")
        if self.chemistry.equilibrium and self.enthalpy != "thermally_perfect":
            raise OptionError("enthalpy", "chemistry='equilibrium' needs "
                              "enthalpy='thermally_perfect': its energy equation carries the "
                              "heats of formation (h = integral of Cp dT plus h_f), which the "
                              "thesis' h = Cp T cannot represent")
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name.endswith("_steps") and not (isinstance(value, int) and value >= 4):
                raise OptionError(f.name, f"{f.name} must be an integer >= 4, got {value!r}")
        for name in ("cp_blend_width", "wall_heat_softness", "cooling_softness", "sonic_floor",
                     "chemical_time", "burn_rate_coefficient", "choke_step_deg"):
            if not getattr(self, name) > 0:
                raise OptionError(name, f"{name} must be positive, got {getattr(self, name)}")
        if self.choked_margin is not None and not self.choked_margin > 0:
            raise OptionError("choked_margin", "choked_margin must be positive or None, "
                                               f"got {self.choked_margin!r}")
        if not self.magnet_volume_factor >= 1.0:
            raise OptionError("magnet_volume_factor", "magnet_volume_factor must be at least 1, "
                                                      f"got {self.magnet_volume_factor!r}")
        if self.magnet_specific_stored_energy is not None and \
                not self.magnet_specific_stored_energy > 0:
            raise OptionError("magnet_specific_stored_energy",
                              "magnet_specific_stored_energy must be positive [J/kg], got "
                              f"{self.magnet_specific_stored_energy!r}")

    @property
    def sonic_guard(self) -> SonicFloor | None:
        """The march's sonic floor: None for the exact formulation."""
        return SonicFloor(self.sonic_floor, self.choked_margin) if self.smooth else None

    @property
    def smooth(self) -> bool:
        return self.formulation == "smooth"

    @property
    def thermo(self) -> ThermoOptions:
        """Gas-model options implied by this configuration."""
        return ThermoOptions(self.enthalpy, self.formulation, self.cp_blend_width)

    def with_steps(self, factor: float) -> "EngineConfig":
        """The same configuration with every step count scaled by ``factor``."""
        return replace(self, **{f.name: max(4, int(round(getattr(self, f.name) * factor)))
                                for f in fields(self) if f.name.endswith("_steps")})


def _constant_with_mobility(model, mobility) -> ConstantConductivity:
    """``ConstantConductivity(mobility)``, if ``model`` is the constant conductivity."""
    try:
        constant = ConstantConductivity(mobility)  # checks the number
    except ValueError as error:
        raise OptionError("hall_parameter_per_tesla", str(error)) from None
    if model not in ("constant", ConstantConductivity(), constant):
        raise OptionError("hall_parameter_per_tesla",
                          "hall_parameter_per_tesla sets beta = mu_e B of conductivity_model "
                          f"'constant' only, not of {model!r} (the seeded plasma computes beta)")
    return constant


def _model(name, value, models):
    """The default model object of the ``models`` entry ``value`` of field ``name``."""
    if value not in models:
        raise OptionError(name, f"{name} must be one of {', '.join(map(repr, models))}, "
                                f"not {value!r}")
    return models[value]()
