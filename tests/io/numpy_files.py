#!/usr/bin/env python3
"""numpy's side of udil's .npy/.npz interoperability tests.

    numpy_files.py write DIR   writes arrays and expert datasets with numpy itself (np.save,
                               np.savez, np.savez_compressed); io_tests reads them.
    numpy_files.py check DIR   loads the files io_tests wrote (NumpyInterop.WriteFilesForNumpy)
                               and the shipped walker experts with np.load and checks every
                               value; exits 1 on any mismatch.

The values follow simple formulas that tests/io/numpy_files_test.cpp repeats in C++. The committed
files in tests/io/data/ were made with `numpy_files.py write tests/io/data` (numpy 1.24.2).
"""
import os
import sys

import numpy as np


def grid(rows, cols, dtype=np.float64):
    """element [i, j] = i - j / 4 (exact in binary)"""
    i, j = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    return (i - j / 4.0).astype(dtype)


def expert(lengths, dim, act_dim, obs_dtype=np.float64):
    """A Stable-Baselines expert dataset; row r of obs is [r + c / 8 for c in range(dim)]."""
    n = sum(lengths)
    obs = (np.arange(n)[:, None] + np.arange(dim)[None, :] / 8.0).astype(obs_dtype)
    actions = -(np.arange(n)[:, None] * 2.0 + np.arange(act_dim)[None, :])
    rewards = np.arange(n) * 0.25
    starts = np.zeros(n, dtype=bool)
    returns = []
    row = 0
    for length in lengths:
        starts[row] = True
        returns.append(rewards[row:row + length].sum())
        row += length
    return dict(obs=obs, actions=actions, rewards=rewards,
                episode_returns=np.array(returns), episode_starts=starts)


def write(out):
    os.makedirs(out, exist_ok=True)
    p = lambda name: os.path.join(out, name)
    np.save(p("f8_c.npy"), grid(3, 4))
    np.save(p("f8_fortran.npy"), np.asfortranarray(grid(3, 4)))
    np.save(p("f8_big.npy"), grid(3, 4).astype(">f8"))
    np.save(p("f4.npy"), grid(2, 5, np.float32))
    np.save(p("i4.npy"), np.arange(-3, 3, dtype=np.int32).reshape(2, 3))
    np.save(p("i8_big.npy"), np.arange(-3, 3, dtype=">i8"))
    np.save(p("u1.npy"), np.arange(250, 256, dtype=np.uint8))
    np.save(p("b1.npy"), np.array([True, False, False, True]))
    np.save(p("scalar.npy"), np.float64(2.5))
    np.save(p("empty.npy"), np.zeros((0, 3)))
    np.save(p("f8_3d_fortran.npy"), np.asfortranarray(np.arange(24.0).reshape(2, 3, 4)))
    with open(p("f8_v2.npy"), "wb") as f:
        np.lib.format.write_array(f, grid(3, 4), version=(2, 0))
    np.savez(p("expert_stored.npz"), **expert([4, 2, 3], 3, 2))
    np.savez_compressed(p("expert_compressed.npz"), **expert([5, 1, 6], 4, 1, np.float32))
    minimal = expert([3, 3], 2, 1)
    np.savez_compressed(p("expert_minimal.npz"), obs=minimal["obs"],
                        episode_starts=minimal["episode_starts"])
    bad = expert([4, 2, 3], 3, 2)
    bad["obs"][5, 1] = np.nan  # trajectory 1, step 1
    np.savez(p("expert_nan.npz"), **bad)
    np.save(p("states_3d.npy"), np.arange(2 * 5 * 3, dtype=np.float64).reshape(2, 5, 3) / 2)


def check(directory):
    failures = []

    def expect(name, actual, wanted):
        if actual.dtype != wanted.dtype or actual.shape != wanted.shape or not np.array_equal(
                actual, wanted, equal_nan=True):
            failures.append(f"{name}: got {actual.dtype}{actual.shape} {actual!r}, "
                            f"want {wanted.dtype}{wanted.shape} {wanted!r}")

    p = lambda name: os.path.join(directory, name)
    expect("udil_f8.npy", np.load(p("udil_f8.npy")), grid(3, 4))
    expect("udil_f8_big.npy", np.load(p("udil_f8_big.npy")), grid(3, 4).astype(">f8"))
    expect("udil_f4.npy", np.load(p("udil_f4.npy")), grid(2, 5, np.float32))
    expect("udil_i8.npy", np.load(p("udil_i8.npy")), np.arange(-3, 3, dtype=np.int64))
    expect("udil_b1.npy", np.load(p("udil_b1.npy")), np.array([True, False, False, True]))
    fortran = np.load(p("udil_f8_fortran.npy"))
    expect("udil_f8_fortran.npy", fortran, grid(3, 4))
    if not fortran.flags.f_contiguous:
        failures.append("udil_f8_fortran.npy: not loaded as a Fortran-order array")
    for name in ("udil_expert_stored.npz", "udil_expert_compressed.npz"):
        with np.load(p(name)) as z:
            want = expert([4, 2, 3], 3, 2)
            if sorted(z.files) != sorted(want):
                failures.append(f"{name}: keys {sorted(z.files)}, want {sorted(want)}")
                continue
            for key, value in want.items():
                expect(f"{name}[{key}]", z[key], value)
    with np.load(p("udil_expert_short_actions.npz")) as z:
        # trajectories of 3 and 2 states with T-1 actions: NaN marks the last state's missing action
        expect("short[episode_starts]", z["episode_starts"], np.array([True, False, False, True, False]))
        expect("short[actions]", z["actions"], np.array([[1.0], [2.0], [np.nan], [3.0], [np.nan]]))
        expect("short[rewards]", z["rewards"], np.array([0.5, 1.5, np.nan, 2.5, np.nan]))
        expect("short[episode_returns]", z["episode_returns"], np.array([2.0, 2.5]))
    expect("udil_states_3d.npy", np.load(p("udil_states_3d.npy")),
           np.arange(2 * 5 * 3, dtype=np.float64).reshape(2, 5, 3) / 2)
    with np.load(p("udil_checkpoint.ckpt")) as z:
        if sorted(z.files) != ["f4", "steps", "udil_checkpoint"]:
            failures.append(f"udil_checkpoint.ckpt: keys {sorted(z.files)}")
        else:
            expect("checkpoint[f4]", z["f4"], grid(2, 5, np.float32))
            expect("checkpoint[steps]", z["steps"], np.array([3, 1 << 20], dtype=np.uint64))
            expect("checkpoint[udil_checkpoint]", z["udil_checkpoint"], np.array([2], dtype=np.uint64))
    with np.load(p("udil_parameters.ckpt")) as z:
        expect("parameters[shape]", z["shape"], np.array([2, 3], dtype=np.uint64))
        expect("parameters[parameters]", z["parameters"], np.arange(6, dtype=np.float64).reshape(6, 1))
    # An Mlp of sizes [2, 3, 1] with parameters 0..12: one array per layer, weights out x in.
    with np.load(p("udil_mlp.ckpt")) as z:
        if sorted(z.files) != ["layer0/bias", "layer0/weight", "layer1/bias", "layer1/weight",
                               "shape", "udil_checkpoint"]:
            failures.append(f"udil_mlp.ckpt: keys {sorted(z.files)}")
        else:
            expect("mlp[shape]", z["shape"], np.array([2, 3, 1], dtype=np.uint64))
            expect("mlp[layer0/weight]", z["layer0/weight"], np.arange(6.0).reshape(2, 3).T)
            expect("mlp[layer0/bias]", z["layer0/bias"], np.array([[6.0], [7.0], [8.0]]))
            expect("mlp[layer1/weight]", z["layer1/weight"], np.array([[9.0, 10.0, 11.0]]))
            expect("mlp[layer1/bias]", z["layer1/bias"], np.array([[12.0]]))
    # The shipped walker experts: an Mlp's layer sizes and each layer's float32 arrays.
    data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "walker", "data")
    for body in ("hopper", "walker", "cheetah"):
        with np.load(os.path.join(data, f"{body}_expert.ckpt")) as z:
            sizes = [int(s) for s in z["shape"]]
            for l, (a, b) in enumerate(zip(sizes[:-1], sizes[1:])):
                for part, shape in (("weight", (b, a)), ("bias", (b, 1))):
                    name = f"layer{l}/{part}"
                    if name not in z.files:
                        failures.append(f"{body}_expert.ckpt: no {name}")
                    elif z[name].dtype != np.float32 or z[name].shape != shape:
                        failures.append(f"{body}_expert.ckpt: {name} {z[name].dtype}"
                                        f"{z[name].shape}, the sizes {sizes} need {shape} float32")
    for f in failures:
        print("MISMATCH", f)
    if failures:
        return 1
    print(f"numpy {np.__version__} read every udil-written file correctly")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("write", "check"):
        sys.exit(__doc__)
    sys.exit(write(sys.argv[2]) if sys.argv[1] == "write" else check(sys.argv[2]))
