"""The one-file HDF5 format of an ``animeme.model.Model``: write, read and validate.

Layout (format_version 1)::

    /                    attrs: format="animeme-model", format_version, name, kind, created,
                                params (JSON: lam per method, var_floor, av_lead_s, dominance,
                                solve_rate, diff_order), meta (JSON)
    /channels            (C,) str
    /basis/{x0,B,lower,upper,explained}    (C,), (N, C), (N,), (N,), (N,)
    /neutral             (C,)  the rest face (mean of SIL frames), the metrics' reference
    /weight_var          (N,)  variance of each basis weight over the training frames
    /train_ids           (U,) str
    /inventories/NAME/{tri,bi,uni}/{keys,count,coef,var}   (K,), (K,), (K,6,N), (K,G,N)
    /inventories/NAME/flat/{keys,count,mean,var}           (K,), (K,), (K,N), (K,N)
    /inventories/NAME/durations/{keys,mean,std,count}      (K,) each
    /inventories/NAME/dur/{keys,count,mean,sd,slope}       optional (phones, since issue 22): the
                         duration slopes, (P,), (P,), (P,) log s, (P,), (P, 6, N) (``animeme.duration``)
    /inventories/NAME/keyposes/{tri,bi,uni}/{keys,count,pose,var,tau}   bilabial closures
    /inventories/NAME/{ctri,rbi,cbi,crt}/{keys,count,coef,var}   optional: the class levels
    /inventories/NAME/{add,addl,addr,adds}/{keys,count,coef,var}  optional: the additive level
    /frame/template      (K, 3) optional (points models): the face frame's neutral template, mm;
                         attrs: stable_points (S,) int, the points head alignment fits on
    /avatar/{speech,explained}   (C,) int8, (C,)  optional (weights models): the channels
                         phones drive and their held-out R^2; attrs threshold, blinks (JSON
                         ``BlinkStats.to_dict()`` or null)  (``animeme.avatar.AvatarLayer``)

The groups ``tri``, ``bi`` and ``uni`` hold the context levels ``triphone``, ``biphone``
(left) and ``phone`` (the phone alone) of ``animeme.animemes.LEVELS``; ``ctri``, ``rbi``, ``cbi``
and ``crt`` its ``class-triphone``, ``right-biphone``, ``class-biphone`` and ``class-right`` (the phones inventory of
a model built since they existed; a file without them loads with none, and its
``params.contexts`` is ``"paper"``; a file's class levels are read only when its
``params.contexts`` consults them: validation never chose them, and builds no longer fit them). ``add``, ``addl``, ``addr`` and ``adds`` are the ``additive`` level's
intercept (keyed by phone; var the residual V), left and right effects, and the neighbour-pose
slopes (rows ``left``, ``right``, and since issue 11f ``left2``, ``right2``, ``left3``, ``right3``: the phones beyond the
neighbours; a file with the first two only predicts without them) (``animeme.animemes.Additive``; var zero but the intercept's), written since issue 11's second part; a file without them loads with none. ``params`` is ``Params.to_dict()`` (a key a file lacks reads
as its default). A file without ``/frame`` (older, or a weights model) loads with
``Model.frame`` None.

``NAME`` is ``phones`` and, optionally, ``visemes:SCHEME``. A file without ``avatar`` (written
before it existed) loads with ``Model.avatar`` None. ``load_model`` reads everything
into numpy arrays (no h5py handle escapes), checks shapes against each other and returns a
frozen ``Model`` whose arrays are read-only. Anything else raises ``ModelFormatError``.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING

import numpy as np

from animeme.additive import Additive
from animeme.animemes import CLASS_LEVELS, CONTEXTS, Inventory, PAPER_LEVELS
from animeme.duration import DurationTable
from animeme.keyposes import KeyLevel
from animeme.tables import Flat, GRID, Level, N_COEF
from animeme.avatar import AvatarLayer, BlinkStats
from animeme.errors import CorpusError, InvalidInput, ModelFormatError
from animeme.frame import check_frame
from animeme.model import Model, freeze
from animeme.levels import LEVEL_OBJECTS
from animeme.params import Params
from model_store import snapshot

if TYPE_CHECKING:
    import h5py

FORMAT = "animeme-model"
FORMAT_VERSION = 1
# On-disk group of each context level, as the levels declare them (``animeme.levels``;
# format_version 1 spelled them short), and the additive level's groups by table (the slopes
# are optional within it).
_GROUP = {name: lv.group for name, lv in LEVEL_OBJECTS.items()}
_ADDITIVE = LEVEL_OBJECTS["additive"].groups


def _ro(a) -> np.ndarray:
    """``a`` as a read-only array (no copy of an array just read)."""
    a = np.asarray(a)
    a.setflags(write=False)
    return a


# ------------------------------------------------------------------------------- writing


def _str_dtype():
    import h5py

    return h5py.string_dtype(encoding="utf-8")


def _write_level(g: h5py.Group, lv: Level) -> None:
    g.create_dataset("keys", data=np.array(lv.keys, dtype=object), dtype=_str_dtype())
    g.create_dataset("count", data=lv.count.astype(np.int32))
    g.create_dataset("coef", data=lv.coef.astype(np.float32), compression="gzip", shuffle=True)
    g.create_dataset("var", data=lv.var.astype(np.float32), compression="gzip", shuffle=True)


def save_model(model: Model, path: str | os.PathLike) -> Path:
    """Write ``model`` to ``path`` atomically (temp file in the same folder, then rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    import h5py

    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".h5", dir=path.parent)
    os.close(fd)
    try:
        with h5py.File(tmp, "w") as f:
            f.attrs.update(format=FORMAT, format_version=FORMAT_VERSION, name=model.name,
                           kind=model.kind, created=model.created,
                           params=json.dumps(model.params.to_dict()), meta=json.dumps(dict(model.meta)))
            f.create_dataset("channels", data=np.array(model.channels, dtype=object), dtype=_str_dtype())
            b = f.create_group("basis")
            for k in ("x0", "B", "lower", "upper", "explained"):
                b.create_dataset(k, data=getattr(model, k).astype(np.float64))
            f.create_dataset("neutral", data=model.neutral.astype(np.float64))
            f.create_dataset("weight_var", data=model.weight_var.astype(np.float64))
            f.create_dataset("train_ids", data=np.array(model.train_ids, dtype=object), dtype=_str_dtype())
            if model.frame is not None:
                fr = f.create_dataset("frame/template", data=model.frame.template.astype(np.float64))
                fr.attrs["stable_points"] = np.asarray(model.frame.stable, dtype=np.int32)
            for name, inv in model.inventories.items():
                g = f.create_group(f"inventories/{name}")
                for lvl, table in inv.levels.items():
                    if lvl != "additive":
                        _write_level(g.create_group(_GROUP[lvl]), table)
                if inv.additive is not None:
                    for part, grp in _ADDITIVE.items():
                        if getattr(inv.additive, part) is not None:
                            _write_level(g.create_group(grp), getattr(inv.additive, part))
                fl = g.create_group("flat")
                fl.create_dataset("keys", data=np.array(inv.flat.keys, dtype=object), dtype=_str_dtype())
                fl.create_dataset("count", data=inv.flat.count.astype(np.int32))
                fl.create_dataset("mean", data=inv.flat.mean.astype(np.float32))
                fl.create_dataset("var", data=inv.flat.var.astype(np.float32))
                if inv.keyposes:
                    for lvl, kl in inv.keyposes.items():
                        kg = g.create_group(f"keyposes/{_GROUP[lvl]}")
                        kg.create_dataset("keys", data=np.array(kl.keys, dtype=object), dtype=_str_dtype())
                        kg.create_dataset("count", data=kl.count.astype(np.int32))
                        for k in ("pose", "var", "tau"):
                            kg.create_dataset(k, data=getattr(kl, k).astype(np.float32))
                if inv.duration is not None:
                    _write_duration(g.create_group("dur"), inv.duration)
                d = g.create_group("durations")
                d.create_dataset("keys", data=np.array(inv.dur_keys, dtype=object), dtype=_str_dtype())
                d.create_dataset("mean", data=inv.dur_mean.astype(np.float64))
                d.create_dataset("std", data=inv.dur_std.astype(np.float64))
                d.create_dataset("count", data=inv.dur_count.astype(np.int32))
            if model.avatar is not None:
                _write_avatar(f.create_group("avatar"), model.avatar)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _write_duration(g: h5py.Group, t: DurationTable) -> None:
    g.create_dataset("keys", data=np.array(t.keys, dtype=object), dtype=_str_dtype())
    g.create_dataset("count", data=t.count.astype(np.int32))
    g.create_dataset("mean", data=t.mean.astype(np.float64))
    g.create_dataset("sd", data=t.sd.astype(np.float64))
    g.create_dataset("slope", data=t.slope.astype(np.float32), compression="gzip", shuffle=True)


def _read_duration(g: h5py.Group, N: int, where: str) -> DurationTable:
    t = DurationTable(_strs(g["keys"]), _ro(g["count"][()]), _ro(g["mean"][()]), _ro(g["sd"][()]),
                      _ro(g["slope"][()].astype(np.float64)))
    K = len(t.keys)
    if t.mean.shape != (K,) or t.sd.shape != (K,) or t.slope.shape != (K, N_COEF, N):
        raise ModelFormatError(f"{where}/dur: inconsistent shapes")
    return t


def _write_avatar(g: h5py.Group, av: AvatarLayer) -> None:
    g.create_dataset("speech", data=np.asarray(av.speech, dtype=np.int8))
    g.create_dataset("explained", data=np.asarray(av.explained, dtype=np.float64))
    g.attrs["threshold"] = float(av.threshold)
    g.attrs["blinks"] = json.dumps(av.blinks.to_dict() if av.blinks is not None else None)


# ------------------------------------------------------------------------------- loading


def _read_avatar(g: h5py.Group, C: int, where: str) -> AvatarLayer:
    speech, explained = g["speech"][()], g["explained"][()].astype(np.float64)
    if speech.shape != (C,) or explained.shape != (C,):
        raise ModelFormatError(f"{where}: avatar shapes {speech.shape}, {explained.shape} do "
                               f"not fit {C} channels")
    blinks = json.loads(g.attrs["blinks"])
    try:
        stats = BlinkStats.from_dict(blinks) if blinks is not None else None
    except (KeyError, TypeError) as exc:
        raise ModelFormatError(f"{where}: invalid avatar blinks ({exc})") from None
    return AvatarLayer(_ro(speech.astype(bool)), _ro(explained), float(g.attrs["threshold"]), stats)


def _strs(ds) -> tuple[str, ...]:
    return tuple(ds.asstr()[()].tolist()) if ds.shape != (0,) else ()


def _read_level(g: h5py.Group, N: int, where: str) -> Level:
    keys = _strs(g["keys"])
    count, coef, var = g["count"][()], g["coef"][()].astype(np.float64), g["var"][()].astype(np.float64)
    K = len(keys)
    if count.shape != (K,) or coef.shape != (K, N_COEF, N) or var.shape != (K, GRID, N):
        raise ModelFormatError(f"{where}: inconsistent shapes (keys {K}, count {count.shape}, "
                               f"coef {coef.shape}, var {var.shape}; basis N={N})")
    return Level(keys, _ro(count), _ro(coef), _ro(var))


def _read_inventory(g: h5py.Group, N: int, where: str, wanted: tuple[str, ...]) -> Inventory:
    """One inventory; of the class levels only those in ``wanted`` (the levels the file's
    ``params.contexts`` consults: a model made before validation stopped fitting them may hold
    the others, which nothing reads)."""
    levels = {lv: _read_level(g[_GROUP[lv]], N, f"{where}/{_GROUP[lv]}") for lv in PAPER_LEVELS}
    classes = {lv: _read_level(g[_GROUP[lv]], N, f"{where}/{_GROUP[lv]}")
               for lv in CLASS_LEVELS if _GROUP[lv] in g and lv in wanted} or None
    additive = None
    if "add" in g:
        missing = [grp for grp in ("addl", "addr") if grp not in g]
        if missing:
            raise ModelFormatError(f"{where}: the additive level's groups {missing} are missing")
        additive = Additive(**{part: _read_level(g[grp], N, f"{where}/{grp}")
                               for part, grp in _ADDITIVE.items() if grp in g})
    fl = g["flat"]
    fkeys = _strs(fl["keys"])
    flat = Flat(fkeys, _ro(fl["count"][()]), _ro(fl["mean"][()].astype(np.float64)),
                _ro(fl["var"][()].astype(np.float64)))
    if flat.mean.shape != (len(fkeys), N) or flat.var.shape != (len(fkeys), N):
        raise ModelFormatError(f"{where}/flat: inconsistent shapes")
    d = g["durations"]
    keyposes = None
    if "keyposes" in g:
        keyposes = {}
        level_of = {grp: lvl for lvl, grp in _GROUP.items()}
        for grp in g["keyposes"]:
            kg = g["keyposes"][grp]
            lvl = level_of[grp]
            kl = KeyLevel(_strs(kg["keys"]), _ro(kg["count"][()]),
                          *(_ro(kg[k][()].astype(np.float64)) for k in ("pose", "var", "tau")))
            if kl.pose.shape != (len(kl.keys), N) or kl.tau.shape != (len(kl.keys),):
                raise ModelFormatError(f"{where}/keyposes/{grp}: inconsistent shapes")
            keyposes[lvl] = kl
    duration = _read_duration(g["dur"], N, where) if "dur" in g else None
    return Inventory(**levels, flat=flat, dur_keys=_strs(d["keys"]), dur_mean=_ro(d["mean"][()]),
                     dur_std=_ro(d["std"][()]), dur_count=_ro(d["count"][()]), keyposes=keyposes,
                     classes=classes, additive=additive, duration=duration)


def load_model(path: str | os.PathLike) -> Model:
    """Read and validate a model file; raise ``ModelFormatError`` for anything else.

    The file's contents are read once into arrays (``model_store.snapshot``) and kept in the
    machine's model cache, which the next load of the same, unchanged file reads instead (no
    HDF5); either way ``_read`` validates them."""
    path = Path(path)
    if not path.is_file():
        raise ModelFormatError(f"{path}: no such model file")
    entry = snapshot.cache_path(path)
    if entry is not None and entry.is_file():
        try:
            tree = snapshot.load(entry)
            os.utime(entry)                                  # recently used
            return _read(tree, path)
        except (KeyError, OSError, ValueError, TypeError, json.JSONDecodeError, ModelFormatError):
            entry.unlink(missing_ok=True)                    # a broken entry: read the file
    import h5py

    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise ModelFormatError(f"{path}: not an HDF5 file ({exc.__class__.__name__})") from None
    try:
        with f:
            tree = snapshot.snapshot(f)
        model = _read(tree, path)
    except ModelFormatError:
        raise
    except (KeyError, OSError, ValueError, TypeError, json.JSONDecodeError) as exc:
        raise ModelFormatError(f"{path}: corrupt or incomplete animeme model ({exc})") from None
    if entry is not None:
        snapshot.remember(tree, entry)
    return model


def _read_frame(f: h5py.File, C: int, path: Path):
    """The optional face frame; ModelFormatError if it is there but broken."""
    if "frame" not in f:
        return None
    ds = f["frame/template"]
    try:
        frame = check_frame(ds[()], ds.attrs["stable_points"].tolist(), f"{path}: /frame")
    except CorpusError as exc:
        raise ModelFormatError(str(exc)) from None
    if 3 * frame.n_points != C:
        raise ModelFormatError(f"{path}: /frame/template has {frame.n_points} points, the "
                               f"model {C} channels")
    frame.template.setflags(write=False)
    return frame


def _read(f: h5py.File, path: Path) -> Model:
    if f.attrs.get("format") != FORMAT:
        raise ModelFormatError(f"{path}: not an animeme model (format attribute is "
                               f"{f.attrs.get('format')!r}, expected {FORMAT!r})")
    version = int(f.attrs.get("format_version", -1))
    if version != FORMAT_VERSION:
        raise ModelFormatError(f"{path}: unsupported model format_version {version}; "
                               f"this animeme reads {FORMAT_VERSION}")
    channels = _strs(f["channels"])
    b = f["basis"]
    x0, B = b["x0"][()], b["B"][()]
    C, N = len(channels), B.shape[0]
    if x0.shape != (C,) or B.shape != (N, C):
        raise ModelFormatError(f"{path}: basis shapes {x0.shape}, {B.shape} do not fit {C} channels")
    try:
        params = Params.from_dict(json.loads(f.attrs["params"]))
    except (InvalidInput, TypeError) as exc:
        raise ModelFormatError(f"{path}: invalid `params` attribute ({exc})") from None
    wanted = CONTEXTS[params.contexts]
    invs = {n: _read_inventory(f["inventories"][n], N, f"{path}:inventories/{n}", wanted)
            for n in f["inventories"]}
    if "phones" not in invs:
        raise ModelFormatError(f"{path}: the model has no `phones` inventory")
    kind = str(f.attrs["kind"])
    if kind not in ("points", "weights"):
        raise ModelFormatError(f"{path}: unknown model kind {kind!r}")
    model = Model(
        frame=_read_frame(f, C, path),
        name=str(f.attrs["name"]), kind=kind, channels=channels, x0=x0, B=B,
        lower=b["lower"][()], upper=b["upper"][()], explained=b["explained"][()],
        neutral=f["neutral"][()], weight_var=f["weight_var"][()],
        inventories=MappingProxyType(invs), params=params,
        train_ids=_strs(f["train_ids"]), meta=MappingProxyType(json.loads(f.attrs["meta"])),
        created=str(f.attrs.get("created", "")),
        avatar=_read_avatar(f["avatar"], C, f"{path}:avatar") if "avatar" in f else None,
    )
    return freeze(model)
