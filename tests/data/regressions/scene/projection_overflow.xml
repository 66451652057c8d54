<world>
<camera><position x="5" y="5" z="5"/><lookAt x="0" y="0" z="0"/><projection fov="60" near="2e38" far="3e38"/></camera>
<group/>
</world>
