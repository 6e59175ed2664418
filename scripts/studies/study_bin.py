"""The engines and inputs a background study runs: copied once into a folder
of its own, so that rebuilding the project never changes a running study
(delete the folder to pick up a new build)."""
import pathlib
import shutil

HERE = pathlib.Path(__file__).resolve().parents[2]


def stage_bin(bindir):
    bindir.mkdir(parents=True, exist_ok=True)
    for src in ["build/apps/bagnold", "build/plugin/lammps/bagnold-lmp"]:
        dst = bindir / pathlib.Path(src).name
        if not dst.exists():
            shutil.copy2(HERE / src, dst)
    inputs = bindir / "inputs"
    if not inputs.exists():
        shutil.copytree(HERE / "inputs", inputs)
    return bindir
