<ExternalLoads>
<objects>
<ExternalForce name="x">
<applied_to_body>calcn r</applied_to_body>
<force_identifier>f</force_identifier>
<isDisabled>maybe</isDisabled>
</ExternalForce>
</objects>
<datafile>a</datafile><datafile>b</datafile>
</ExternalLoads>
