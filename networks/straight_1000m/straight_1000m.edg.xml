<edges>
    <edge id="t01_run" from="t01_start" to="t01_1000" numLanes="1" speed="100.0"><param key="iri" value="2.0"/></edge>
    <edge id="t01_out" from="t01_1000" to="t01_end" numLanes="1" speed="100.0"><param key="iri" value="2.0"/></edge>
    <edge id="t02_run" from="t02_start" to="t02_1000" numLanes="1" speed="100.0"><param key="iri" value="2.0"/></edge>
    <edge id="t02_out" from="t02_1000" to="t02_end" numLanes="1" speed="100.0"><param key="iri" value="2.0"/></edge>
    <edge id="t03_run" from="t03_start" to="t03_1000" numLanes="1" speed="100.0"><param key="iri" value="2.0"/></edge>
    <edge id="t03_out" from="t03_1000" to="t03_end" numLanes="1" speed="100.0"><param key="iri" value="2.0"/></edge>
    <edge id="t04_run" from="t04_start" to="t04_1000" numLanes="1" speed="100.0"><param key="iri" value="2.0"/></edge>
    <edge id="t04_out" from="t04_1000" to="t04_end" numLanes="1" speed="100.0"><param key="iri" value="2.0"/></edge>
    <edge id="t05_run" from="t05_start" to="t05_1000" numLanes="1" speed="100.0"><param key="iri" value="3.0"/></edge>
    <edge id="t05_out" from="t05_1000" to="t05_end" numLanes="1" speed="100.0"><param key="iri" value="3.0"/></edge>
    <edge id="t06_run" from="t06_start" to="t06_1000" numLanes="1" speed="100.0"><param key="iri" value="3.0"/></edge>
    <edge id="t06_out" from="t06_1000" to="t06_end" numLanes="1" speed="100.0"><param key="iri" value="3.0"/></edge>
    <edge id="t07_run" from="t07_start" to="t07_1000" numLanes="1" speed="100.0"><param key="iri" value="3.0"/></edge>
    <edge id="t07_out" from="t07_1000" to="t07_end" numLanes="1" speed="100.0"><param key="iri" value="3.0"/></edge>
    <edge id="t08_run" from="t08_start" to="t08_1000" numLanes="1" speed="100.0"><param key="iri" value="3.0"/></edge>
    <edge id="t08_out" from="t08_1000" to="t08_end" numLanes="1" speed="100.0"><param key="iri" value="3.0"/></edge>
    <edge id="t09_run" from="t09_start" to="t09_1000" numLanes="1" speed="100.0"><param key="iri" value="3.5"/></edge>
    <edge id="t09_out" from="t09_1000" to="t09_end" numLanes="1" speed="100.0"><param key="iri" value="3.5"/></edge>
    <edge id="t10_run" from="t10_start" to="t10_1000" numLanes="1" speed="100.0"><param key="iri" value="3.5"/></edge>
    <edge id="t10_out" from="t10_1000" to="t10_end" numLanes="1" speed="100.0"><param key="iri" value="3.5"/></edge>
    <edge id="t11_run" from="t11_start" to="t11_1000" numLanes="1" speed="100.0"><param key="iri" value="3.5"/></edge>
    <edge id="t11_out" from="t11_1000" to="t11_end" numLanes="1" speed="100.0"><param key="iri" value="3.5"/></edge>
    <edge id="t12_run" from="t12_start" to="t12_1000" numLanes="1" speed="100.0"><param key="iri" value="3.5"/></edge>
    <edge id="t12_out" from="t12_1000" to="t12_end" numLanes="1" speed="100.0"><param key="iri" value="3.5"/></edge>
</edges>
