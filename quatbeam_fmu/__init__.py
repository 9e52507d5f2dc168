"""The Python host side of the quatbeam FMUs: `pack` (a scene file -> an FMU with the library's
packer; the `quatbeam` command of `cli`), `master` (one FMU driven with input slopes),
`harness` (one FMU2Slave layer with a routed logger), `artefacts` (where a checkout's built FMUs
and library reference runs are), `loads` (the hosts' scene inputs) and `stability` (the
stability suite shared by tests/stability and report/stability.py)."""

from .harness import STATUS, FMICallException, Slave, Unpacked, unpack

__all__ = ["FMICallException", "STATUS", "Slave", "Unpacked", "unpack"]
