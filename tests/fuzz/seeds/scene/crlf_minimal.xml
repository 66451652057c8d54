<world>
<camera><position x="1" y="1" z="1"/><lookAt x="0" y="0" z="0"/></camera>
<lights/>
<group><transform/><models/></group>
</world>
