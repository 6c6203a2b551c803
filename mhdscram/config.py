"""Every constant of the thesis model and the physics options, in one frozen dataclass."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Literal

from .components.models import (CHEMISTRY_MODELS, CONDUCTIVITY_MODELS, ELECTRODES,
                                ConstantConductivity, FrozenAfterChemistry, FrozenChemistry,
                                SeededConductivity, SegmentedFaraday)
from .components.electrode_losses import LOSS_MODELS, loss_model
from .components.electrodes import SECTIONED_WIRINGS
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
        it needs ``enthalpy="thermally_perfect"``; :mod:`mhdscram.gas.shifting`), or
        ``"finite_rate"`` (the kinetics of Burke et al. 2012 reacts what the burn law has
        mixed, marched by CVODES; also ``enthalpy="thermally_perfect"``;
        :mod:`mhdscram.gas.finite_rate`), or ``"frozen_after"`` (shifting equilibrium up
        to ``freeze_at``, frozen after it).
    freeze_at : str or None
        The freezing station of ``chemistry="frozen_after"``: ``"combustor_exit"``
        (default) or ``"generator_exit"`` (also the nozzle's throat: the nozzle only
        diverges). Sets ``chemistry`` to ``FrozenAfterChemistry(freeze_at)``; only with
        that chemistry.
    seed : ``"K"`` (default) or ``"Cs"``: the seed element of ``conductivity_model="seeded"``
        (sigma and beta from the local plasma; the design input ``seed_mass_fraction``).
    hall_parameter_per_tesla : float or None
        The electron mobility mu_e [1/T] of the constant conductivity, beta = mu_e B
        (a finite number >= 0); sets ``conductivity_model`` to
        ``ConstantConductivity(mu_e)``. None (default): the model's own (0 in the thesis).
        Not with the seeded plasma, which computes beta from the local gas.

    Electrode losses (:mod:`mhdscram.components.electrode_losses`)
    -------------------------------------------------------------
    electrode_losses : ``"none"`` (default: ideal electrodes, the thesis), ``"sheath"``
        (a fixed anode-plus-cathode drop) or ``"boundary_layer"`` (the sheath drop plus
        the resistance of both electrode walls' thermal boundary layers, the walls at
        ``generator_wall_temperature``, the one number of the wall heat and the layers).
    electrode_sheath_drop : float or None
        Anode-plus-cathode sheath drop V_d [V] per electrode pair (>= 0); no default
        (typically 50-200 V in combustion MHD, docs/model-notes.md): needed by
        ``"sheath"`` and ``"boundary_layer"``.
    electrode_boundary_layer_thickness : float or None
        Thickness of each electrode boundary layer [m]; None (default): the turbulent
        correlation grown from the combustor entry.
    electrode_layer_nodes : int
        Gauss-Legendre points of the layer's resistance quadrature (>= 4).
    electrode_drop_softness : float
        Smooth only: softness [V] of the clip at zero of the voltage that drives the current
        through the sheaths (a sheath passes no current against its drop).
    electrode_sections : int or None
        Sections of the channel each loaded as a whole, N >= 1: continuous Faraday
        electrodes as N pairs, each at one voltage V_k = mean(u B h over the section) / eta;
        a Hall channel as N axial loads, each carrying one current. None (default): every
        station loaded at its own u B / eta (the N -> infinity limit, the model before
        sections). Not with segmented electrodes (loaded segment by segment, the thesis).
    electrode_pitch : float or None
        Axial pitch of the electrode segments [m] (typically 1-3 cm, docs/model-notes.md);
        no default: without it ``max_interelectrode_voltage`` is not computed.

    Generator walls (section 4.4)
    -----------------------------
    generator_friction_coefficient : float
        Cf of the generator walls (the thesis' 0.001; a turbulent layer's
        0.0592 Re_x^(-1/5) is 0.002-0.003 at Re_x 1e6-1e7; docs/model-notes.md).
    generator_stanton_number : float or None
        St of the generator walls' heat loss; None (default): the Reynolds analogy Cf/2 of
        the thesis (Colburn's Cf/2 Pr^(-2/3) is 1.2-1.3 times that at Pr 0.7-0.75).
    generator_wall_temperature : float
        The generator walls' temperature [K] (the thesis' 800 K): of the wall heat and,
        with ``electrode_losses="boundary_layer"``, of the electrode boundary layers.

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
    freeze_at: str | None = None
    magnet_volume_factor: float = 1.0
    magnet_specific_stored_energy: float | None = None
    electrode_losses: Literal["none", "sheath", "boundary_layer"] = "none"
    electrode_sheath_drop: float | None = None
    electrode_boundary_layer_thickness: float | None = None
    electrode_layer_nodes: int = 12
    electrode_drop_softness: float = 1.0
    electrode_pitch: float | None = None
    electrode_sections: int | None = None

    # combustor (section 4.3)
    combustor_friction_coefficient: float = 0.007
    combustor_wall_temperature: float = 1000.0
    burn_rate_coefficient: float = 13.3
    chemical_time: float = 1.0e-3
    # MHD generator (section 4.4)
    generator_friction_coefficient: float = 0.001
    generator_wall_temperature: float = 800.0
    generator_stanton_number: float | None = None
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
        if self.freeze_at is not None:
            if not isinstance(self.chemistry, FrozenAfterChemistry):
                raise OptionError("freeze_at", "freeze_at is the freezing station of "
                                  f"chemistry='frozen_after' only, not of "
                                  f"{self._chemistry_name()!r}")
            object.__setattr__(self, "chemistry", FrozenAfterChemistry(self.freeze_at))
        if self.enthalpy not in ("thesis", "thermally_perfect"):
            raise OptionError("enthalpy", "enthalpy must be 'thesis' or 'thermally_perfect', "
                                          f"not {self.enthalpy!r}")
        if self.formulation not in ("exact", "smooth"):
            raise OptionError("formulation", "formulation must be 'exact' or 'smooth', "
                                             f"not {self.formulation!r}")
        if (self.chemistry.equilibrium or self.chemistry.finite_rate) \
                and self.enthalpy != "thermally_perfect":
            raise OptionError("enthalpy", f"chemistry={self._chemistry_name()!r} needs "
                              "enthalpy='thermally_perfect': its energy equation carries the "
                              "heats of formation (h = integral of Cp dT plus h_f), which the "
                              "thesis' h = Cp T cannot represent")
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name.endswith("_steps") and not (isinstance(value, int) and value >= 4):
                raise OptionError(f.name, f"{f.name} must be an integer >= 4, got {value!r}")
        for name in ("cp_blend_width", "wall_heat_softness", "cooling_softness", "sonic_floor",
                     "chemical_time", "burn_rate_coefficient", "choke_step_deg",
                     "electrode_drop_softness"):
            if not getattr(self, name) > 0:
                raise OptionError(name, f"{name} must be positive, got {getattr(self, name)}")
        if self.choked_margin is not None and not self.choked_margin > 0:
            raise OptionError("choked_margin", "choked_margin must be positive or None, "
                                               f"got {self.choked_margin!r}")
        if not self.magnet_volume_factor >= 1.0:
            raise OptionError("magnet_volume_factor", "magnet_volume_factor must be at least 1, "
                                                      f"got {self.magnet_volume_factor!r}")
        self._check_electrode_losses()
        if self.magnet_specific_stored_energy is not None and \
                not self.magnet_specific_stored_energy > 0:
            raise OptionError("magnet_specific_stored_energy",
                              "magnet_specific_stored_energy must be positive [J/kg], got "
                              f"{self.magnet_specific_stored_energy!r}")

    def _check_electrode_losses(self):
        """The electrode-loss, section and generator-wall options (docs/model-notes.md, "The
        real MHD channel")."""
        if self.electrode_losses not in LOSS_MODELS:
            raise OptionError("electrode_losses", "electrode_losses must be one of "
                              f"{', '.join(map(repr, LOSS_MODELS))}, "
                              f"not {self.electrode_losses!r}")
        drop = self.electrode_sheath_drop
        if self.electrode_losses != "none" and drop is None:
            raise OptionError("electrode_sheath_drop", f"electrode_losses="
                              f"{self.electrode_losses!r} needs electrode_sheath_drop [V] "
                              "(no default: typically 50-200 V)")
        if drop is not None and not 0.0 <= drop < math.inf:
            raise OptionError("electrode_sheath_drop", "electrode_sheath_drop must be a finite "
                              f"number >= 0 [V], got {drop!r}")
        stanton = self.generator_stanton_number
        if stanton is not None and not 0.0 < stanton < 1.0:
            raise OptionError("generator_stanton_number", "generator_stanton_number must be in "
                              f"(0, 1), got {stanton!r}")
        for name in ("generator_friction_coefficient", "generator_wall_temperature"):
            if not 0.0 <= getattr(self, name) < math.inf:
                raise OptionError(name, f"{name} must be a finite number >= 0, got "
                                  f"{getattr(self, name)!r}")
        self._check_sections()
        if self.electrode_pitch is not None and not 0.0 < self.electrode_pitch < math.inf:
            raise OptionError("electrode_pitch", "electrode_pitch must be positive [m], got "
                              f"{self.electrode_pitch!r}")
        thickness = self.electrode_boundary_layer_thickness
        if thickness is not None and not 0.0 < thickness < math.inf:
            raise OptionError("electrode_boundary_layer_thickness",
                              "electrode_boundary_layer_thickness must be positive [m], got "
                              f"{thickness!r}")
        nodes = self.electrode_layer_nodes
        if not (isinstance(nodes, int) and nodes >= 4):
            raise OptionError("electrode_layer_nodes", "electrode_layer_nodes must be an "
                              f"integer >= 4, got {nodes!r}")

    def _check_sections(self):
        sections = self.electrode_sections
        if sections is None:
            return
        if not (isinstance(sections, int) and sections >= 1):
            raise OptionError("electrode_sections", "electrode_sections must be an integer "
                              f">= 1 or None, got {sections!r}")
        if self.electrodes.wiring not in SECTIONED_WIRINGS:
            raise OptionError("electrode_sections", "electrode_sections loads "
                              f"{' or '.join(SECTIONED_WIRINGS)} electrodes, not "
                              f"{self.electrodes.wiring!r} (segmented electrodes are loaded "
                              "segment by segment)")
        if self.chemistry.finite_rate or isinstance(self.chemistry, FrozenAfterChemistry):
            raise OptionError("electrode_sections", "electrode_sections needs a chemistry "
                              "whose march carries no species rows (not "
                              f"{self._chemistry_name()!r})")

    @property
    def electrode_wall_temperature(self) -> float:
        """The electrode walls' temperature [K]: ``generator_wall_temperature``, the one
        number of the generator's wall heat and of its electrode boundary layers."""
        return self.generator_wall_temperature

    @property
    def electrode_loss_model(self):
        """The :mod:`~mhdscram.components.electrode_losses` model of ``electrode_losses``."""
        return loss_model(self.electrode_losses, sheath_drop=self.electrode_sheath_drop,
                          wall_temperature=self.electrode_wall_temperature,
                          thickness=self.electrode_boundary_layer_thickness,
                          nodes=self.electrode_layer_nodes,
                          softness=self.electrode_drop_softness if self.smooth else None)

    def _chemistry_name(self) -> str:
        return next(name for name, model in CHEMISTRY_MODELS.items()
                    if isinstance(self.chemistry, model))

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
