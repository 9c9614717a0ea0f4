"""The one shape of a result that carries the CLI's reports (weld.WeldJob, reach.ReachMap, trajectory.Study,
and without samples collision.StateCheck): the reports rendered by the library through the native object
(python/src/bindings.hpp, bindReport), and the samples as numpy arrays. Private: the public classes are in
weld.py, reach.py, trajectory.py and collision.py."""
import json as _json


class _TextReport:
    """A result whose native object ``_native`` renders the CLI's reports: json(...) (the subclass's to_json
    says its arguments) and text()."""

    __slots__ = ("_native",)

    def to_dict(self, *args, **kwargs):
        """json.loads(self.to_json(...)): a fresh copy, with to_json's arguments."""
        return _json.loads(self.to_json(*args, **kwargs))

    def summary_text(self):
        """The CLI's summary.txt (the library's)."""
        return self._native.text()


class _Report(_TextReport):
    """A _TextReport whose native object also renders the CLI's CSV of the samples: csv()."""

    __slots__ = ()

    def to_csv(self):
        """The CLI's CSV of the samples (the library's)."""
        return self._native.csv()


class _Samples:
    """Samples of a path: one numpy array per name of the subclass's __slots__ (the first, t, the time)."""

    __slots__ = ()

    def __init__(self, d):
        for k in self.__slots__:
            setattr(self, k, d[k])

    def __len__(self):
        return len(self.t)
