<world>
<camera><position x="3e38" y="3e38" z="0"/><lookAt x="-3e38" y="-3e38" z="0"/></camera>
<group/>
</world>
