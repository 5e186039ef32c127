"""Package the host-overhead reference FMUs of `make bench` from one trivial binary.

    python bench/trivial/package.py OUT_DIR TRIVIAL_SO TRIVIAL_ANY_GUID_SO ROTORBLADE_FMU

* Trivial.fmu        one state, one Real output (bench/trivial/modelDescription.xml);
* Trivial9.fmu       the same with nine Real outputs, as many as RotorBlade records, so that
                     fmpy's per-step recording costs the same;
* TrivialSameXML.fmu RotorBlade's own modelDescription.xml over the trivial binary (built
                     with -DRB_ANY_GUID): what fmpy costs for this interface with no model
                     behind it (reading and validating the description included).
"""
import re
import sys
import zipfile
from pathlib import Path

out, so, so_any, rb = Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3]), Path(sys.argv[4])
here = Path(__file__).parent
one = (here / "modelDescription.xml").read_text()

outputs = ["tip.w", "tip.w_dot", "tip.theta", "tip.theta_dot", "root.shear",
           "root.flap_moment", "root.torque", "aero.lift", "rotor.pitch"]
variables = "".join(
    f'    <ScalarVariable name="{n}" valueReference="{i}" causality="output" '
    f'variability="continuous" initial="exact">\n      <Real start="1"/>\n    </ScalarVariable>\n'
    for i, n in enumerate(outputs))
unknowns = "".join(f'      <Unknown index="{i + 1}"/>\n' for i in range(len(outputs)))
nine = re.sub(r"<ModelVariables>.*</ModelVariables>",
              f"<ModelVariables>\n{variables}  </ModelVariables>", one, flags=re.S)
nine = re.sub(r"<Outputs>.*</Outputs>", f"<Outputs>\n{unknowns}    </Outputs>", nine, flags=re.S)
nine = nine.replace("one Real output", "nine Real outputs")
with zipfile.ZipFile(rb) as z:
    same = z.read("modelDescription.xml").decode()

out.mkdir(parents=True, exist_ok=True)
for name, xml, binary, ident in [("Trivial", one, so, "Trivial"), ("Trivial9", nine, so, "Trivial"),
                                 ("TrivialSameXML", same, so_any, "RotorBlade")]:
    with zipfile.ZipFile(out / f"{name}.fmu", "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", xml)
        z.write(binary, f"binaries/linux64/{ident}.so")
    print(f"{out / name}.fmu")
