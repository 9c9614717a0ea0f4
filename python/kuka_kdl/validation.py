"""The URDF validator (validation::validateFile / validateString): XML, structure, joints, limits,
inertias, KDL fidelity, analytic IK and dynamics, as ``kuka-kdl validate``.

``validate(path_or_text)`` never raises for a bad model or an unreadable file: the Report says what is
wrong (``report.valid``, ``report.findings``, ``report.io_error``). It raises TypeError only for an
argument that is neither a path nor URDF text. The validation runs with the GIL released; Ctrl-C stops it
(KeyboardInterrupt).
"""
import dataclasses as _dataclasses
import json as _json
import os as _os

from ._kuka_kdl import _validation as _c

__all__ = ["Finding", "Report", "validate", "validate_file", "validate_string", "codes", "DEFAULT_STATES",
           "DEFAULT_SEED"]

#: validation::Options' defaults (the CLI's --states default and the fixed seed).
DEFAULT_STATES = 10000
DEFAULT_SEED = 20261212


@_dataclasses.dataclass(frozen=True)
class Finding:
    """One finding: a stable code (see codes()), severity 'info' | 'warning' | 'error', the element it is
    about ("joint 'a3'", or '' for the whole model), its 1-based line in the source (0: unknown) and the
    message."""

    code: str
    severity: str
    element: str
    line: int
    message: str

    def to_dict(self):
        """The finding as in the JSON report: severity, code, element, message, line (None when unknown)."""
        return {"severity": self.severity, "code": self.code, "element": self.element, "message": self.message,
                "line": self.line or None}


class Report:
    """All findings about one model (validation::Report), with the strictness it was asked with.

    valid: no errors (strict: no warnings either). source: the path or the source name given with text.
    robot_name: '' if the model could not be parsed. loaded: parsed and converted to a KDL tree.
    io_error: the file could not be read. findings: list of Finding. metrics: dict name -> float
    (docs/validator.md). counts: dict error, warning, info. to_dict() / to_json(): the structure of
    ``kuka-kdl validate --json`` (with ``--strict`` when strict).
    """

    __slots__ = ("_r", "strict", "findings", "metrics")

    def __init__(self, native, strict=False):
        self._r = native
        self.strict = bool(strict)
        self.findings = [Finding(code, sev, element, line, message)
                         for sev, code, element, line, message in native.findings]
        self.metrics = dict(native.metrics)

    valid = property(lambda self: self._r.valid(self.strict), doc="no errors (strict: no warnings either)")
    source = property(lambda self: self._r.source)
    robot_name = property(lambda self: self._r.robot_name)
    loaded = property(lambda self: self._r.loaded)
    io_error = property(lambda self: self._r.io_error)
    counts = property(lambda self: self._r.counts, doc="{'error': n, 'warning': n, 'info': n} (as the JSON's counts)")

    def has(self, code):
        """Whether a finding has this code."""
        return any(f.code == code for f in self.findings)

    def by_severity(self, severity):
        """The findings of one severity ('info', 'warning', 'error')."""
        return [f for f in self.findings if f.severity == severity]

    def to_json(self, indent=2):
        """The report as JSON text, the same bytes as ``kuka-kdl validate --json`` prints (without its final
        newline) for the same source name and options."""
        return self._r.to_json(self.strict, int(indent))

    def to_dict(self):
        """The report as plain Python data: json.loads(self.to_json())."""
        return _json.loads(self.to_json())

    def __bool__(self):
        return self.valid

    def __repr__(self):
        c = self.counts
        head = (f"Report(source={self.source!r}, robot={self.robot_name!r}, valid={self.valid}, "
                f"strict={self.strict}, errors={c['error']}, warnings={c['warning']}, infos={c['info']}")
        if not self.findings:
            return head + ", findings=[])"
        lines = "".join(f"\n  {f!r}," for f in self.findings)
        return head + ", findings=[" + lines + "\n])"


def _options(base, tip, chain_checks, states, seed):
    for name, v in (("base", base), ("tip", tip)):
        if v is not None and not isinstance(v, str):
            raise TypeError(f"validate: {name}: expected a link name (str) or None, got {type(v).__name__}")
    for name, v in (("states", states), ("seed", seed)):
        if isinstance(v, bool) or not isinstance(v, int):
            raise TypeError(f"validate: {name}: expected an int, got {type(v).__name__}")
    # (their ranges: the bindings' one int check, "validate: states: must be in 0..2147483647, got ...")
    # As the CLI's --tip '': an empty tip turns the chain checks off.
    if tip == "":
        chain_checks = False
    return base or "", tip or "", bool(chain_checks), states, seed


def validate_file(path, *, base=None, tip=None, chain_checks=True, states=DEFAULT_STATES, seed=DEFAULT_SEED,
                  strict=False):
    """Validates the URDF file at path (str or os.PathLike). The report's source is the path as given."""
    if not isinstance(path, (str, bytes, _os.PathLike)):
        raise TypeError(f"validate_file: path: expected str or os.PathLike, got {type(path).__name__}")
    p = _os.fsencode(path)
    return Report(_c.validate_file(p, *_options(base, tip, chain_checks, states, seed)), strict)


def validate_string(text, source="<string>", *, base=None, tip=None, chain_checks=True, states=DEFAULT_STATES,
                    seed=DEFAULT_SEED, strict=False):
    """Validates URDF text (str, or bytes taken as they are); source names it in the report."""
    if isinstance(text, str):
        text = text.encode("utf-8", "surrogateescape")
    elif not isinstance(text, (bytes, bytearray)):
        raise TypeError(f"validate_string: text: expected str or bytes, got {type(text).__name__}")
    if not isinstance(source, str):
        raise TypeError(f"validate_string: source: expected str, got {type(source).__name__}")
    return Report(_c.validate_string(bytes(text), source, *_options(base, tip, chain_checks, states, seed)), strict)


def validate(path_or_text, *, base=None, tip=None, chain_checks=True, states=DEFAULT_STATES, seed=DEFAULT_SEED,
             strict=False, source="<string>"):
    """Validates a URDF model: a file or URDF text, told apart thus:

    - an os.PathLike is a path;
    - a str whose first non-whitespace character is '<' is URDF text (named ``source`` in the report),
      any other str is a path;
    - bytes are URDF text.

    base, tip: the chain to check (None: base_link else the root; tool0 else the end of the serial chain);
    tip='' turns the chain checks off (as the CLI's --tip ''). chain_checks=False: structure, limits and
    inertias only. states: random dynamics states and FK configurations (IK round trips: 10x; 0: none).
    seed: of those states (the report is deterministic). strict: warnings make the report invalid.
    Returns a Report; raises TypeError for another type of argument.
    """
    kw = dict(base=base, tip=tip, chain_checks=chain_checks, states=states, seed=seed, strict=strict)
    if isinstance(path_or_text, (bytes, bytearray)):
        return validate_string(path_or_text, source, **kw)
    if isinstance(path_or_text, str) and path_or_text.lstrip().startswith("<"):
        return validate_string(path_or_text, source, **kw)
    if isinstance(path_or_text, (str, _os.PathLike)):
        return validate_file(path_or_text, **kw)
    raise TypeError(f"validate: expected a path (str or os.PathLike) or URDF text (str or bytes), "
                    f"got {type(path_or_text).__name__}")


def codes():
    """Every code the validator can emit: a list of (code, severity, meaning), in docs/validator.md's order."""
    return [tuple(c) for c in _c.codes()]
