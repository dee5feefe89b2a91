"""A report written in LibreOffice Writer (a flat .fodt typeset by soffice headless, for real):
matrices as tables with their label on the line above or in a caption below, decimal commas."""
import shutil
import subprocess

import pytest

from viewcalc.reading import read_report

T = [["1", "0", "0", "-3"], ["0", "1", "0", "-4"], ["0", "0", "1", "0"], ["0", "0", "0", "1"]]
R = [["0", "0", "-1", "0"], ["-0,8000", "0,6000", "0", "0"], ["-0,6000", "-0,8000", "0", "0"],
     ["0", "0", "0", "1"]]
FODT = """<?xml version="1.0" encoding="UTF-8"?>
<office:document xmlns:office="urn:oasis:names:tc:opendocument:xmlns:office:1.0"
 xmlns:text="urn:oasis:names:tc:opendocument:xmlns:text:1.0"
 xmlns:table="urn:oasis:names:tc:opendocument:xmlns:table:1.0"
 office:version="1.2" office:mimetype="application/vnd.oasis.opendocument.text">
<office:body><office:text>
<text:p>Verslag Deel 1 — Caerlen, nr. 3</text:p>
<text:p>T =</text:p>
{t}
<text:p/>
{r}
<text:p>Tabel 2: rotatie R</text:p>
<text:p/>
<text:p>P1 in VC: (-1; -0,2000; 3,6000; 1)</text:p>
<text:p>P2 ligt het dichtst bij de camera.</text:p>
</office:text></office:body></office:document>
"""


def table(rows) -> str:
    body = "".join("<table:table-row>" + "".join(
        f"<table:table-cell><text:p>{v}</text:p></table:table-cell>" for v in row) +
        "</table:table-row>" for row in rows)
    return f'<table:table><table:table-column table:number-columns-repeated="4"/>{body}' \
           "</table:table>"


@pytest.fixture(scope="session")
def writer_pdf(tmp_path_factory):
    soffice = shutil.which("soffice") or shutil.which("libreoffice")
    assert soffice, "LibreOffice Writer (libreoffice-writer-nogui) is part of the setup"
    folder = tmp_path_factory.mktemp("writer")
    (folder / "verslag.fodt").write_text(FODT.format(t=table(T), r=table(R)), encoding="utf-8")
    subprocess.run([soffice, "--headless", f"-env:UserInstallation=file://{folder}/profile",
                    "--convert-to", "pdf", "--outdir", str(folder), str(folder / "verslag.fodt")],
                   check=True, capture_output=True, timeout=180)
    return folder / "verslag.pdf"


def test_writer_tables_label_above_and_caption_below(writer_pdf):
    got = read_report(writer_pdf).values()
    assert got == {"T": T, "R": R, "P1.VC": ["-1", "-0,2000", "3,6000", "1"], "closest": "P2"}
