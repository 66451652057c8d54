<world>
<camera><position x="0" y="0" z="0"/><lookAt x="1e-30" y="0" z="0"/></camera>
<group/>
</world>
