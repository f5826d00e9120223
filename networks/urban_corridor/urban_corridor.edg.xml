<edges>
    <edge id="Ein" from="w" to="a0" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="2.5"/></edge>
    <edge id="Wout" from="a0" to="w" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="2.5"/></edge>
    <edge id="Eout" from="a6" to="e" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="2.5"/></edge>
    <edge id="Win" from="e" to="a6" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="2.5"/></edge>
    <edge id="E0" from="a0" to="a1" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="1.6"/></edge>
    <edge id="W0" from="a1" to="a0" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="1.5"/></edge>
    <edge id="E1" from="a1" to="a2" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="2.4"/></edge>
    <edge id="W1" from="a2" to="a1" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="2.6"/></edge>
    <edge id="E2" from="a2" to="a3" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="4.8"/></edge>
    <edge id="W2" from="a3" to="a2" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="5.2"/></edge>
    <edge id="E3" from="a3" to="a4" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="3.1"/></edge>
    <edge id="W3" from="a4" to="a3" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="3.4"/></edge>
    <edge id="E4" from="a4" to="a5" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="5.9"/></edge>
    <edge id="W4" from="a5" to="a4" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="5.6"/></edge>
    <edge id="E5" from="a5" to="a6" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="2.0"/></edge>
    <edge id="W5" from="a6" to="a5" numLanes="2" speed="13.89" name="Main Street"><param key="iri" value="2.2"/></edge>
    <edge id="N1in" from="n1" to="a1" numLanes="1" speed="11.11" name="Cross Street 1"><param key="iri" value="2.8"/></edge>
    <edge id="N1out" from="a1" to="n1" numLanes="1" speed="11.11" name="Cross Street 1"><param key="iri" value="2.8"/></edge>
    <edge id="S1in" from="s1" to="a1" numLanes="1" speed="11.11" name="Cross Street 1"><param key="iri" value="2.8"/></edge>
    <edge id="S1out" from="a1" to="s1" numLanes="1" speed="11.11" name="Cross Street 1"><param key="iri" value="2.8"/></edge>
    <edge id="N2in" from="n2" to="a2" numLanes="1" speed="11.11" name="Cross Street 2"><param key="iri" value="3.6"/></edge>
    <edge id="N2out" from="a2" to="n2" numLanes="1" speed="11.11" name="Cross Street 2"><param key="iri" value="3.6"/></edge>
    <edge id="S2in" from="s2" to="a2" numLanes="1" speed="11.11" name="Cross Street 2"><param key="iri" value="3.6"/></edge>
    <edge id="S2out" from="a2" to="s2" numLanes="1" speed="11.11" name="Cross Street 2"><param key="iri" value="3.6"/></edge>
    <edge id="N3in" from="n3" to="a3" numLanes="1" speed="11.11" name="Cross Street 3"><param key="iri" value="4.2"/></edge>
    <edge id="N3out" from="a3" to="n3" numLanes="1" speed="11.11" name="Cross Street 3"><param key="iri" value="4.2"/></edge>
    <edge id="S3in" from="s3" to="a3" numLanes="1" speed="11.11" name="Cross Street 3"><param key="iri" value="4.2"/></edge>
    <edge id="S3out" from="a3" to="s3" numLanes="1" speed="11.11" name="Cross Street 3"><param key="iri" value="4.2"/></edge>
    <edge id="N4in" from="n4" to="a4" numLanes="1" speed="11.11" name="Cross Street 4"><param key="iri" value="2.5"/></edge>
    <edge id="N4out" from="a4" to="n4" numLanes="1" speed="11.11" name="Cross Street 4"><param key="iri" value="2.5"/></edge>
    <edge id="S4in" from="s4" to="a4" numLanes="1" speed="11.11" name="Cross Street 4"><param key="iri" value="2.5"/></edge>
    <edge id="S4out" from="a4" to="s4" numLanes="1" speed="11.11" name="Cross Street 4"><param key="iri" value="2.5"/></edge>
    <edge id="N5in" from="n5" to="a5" numLanes="1" speed="11.11" name="Cross Street 5"><param key="iri" value="3.9"/></edge>
    <edge id="N5out" from="a5" to="n5" numLanes="1" speed="11.11" name="Cross Street 5"><param key="iri" value="3.9"/></edge>
    <edge id="S5in" from="s5" to="a5" numLanes="1" speed="11.11" name="Cross Street 5"><param key="iri" value="3.9"/></edge>
    <edge id="S5out" from="a5" to="s5" numLanes="1" speed="11.11" name="Cross Street 5"><param key="iri" value="3.9"/></edge>
</edges>
