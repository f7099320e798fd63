<?xml version="1.0"?>
<!-/collisi%n>
  </link>
  <link name="f1_knlkcue">
  % <collision>
        <="palm"/><child link="f1_knuckle"/>
    <limit lower="0" upper="3.141592654" effort="2	" velocity="3¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¡¦¦¦¦">
    <collision>
      <.0055" rpy="ltyam) drivef. -->
<robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦">
    <collision>
      <orŽ>
    <collision>"/>
    <axis>
 prlink="f1_kne"/><child link="055" rpy="0 0 0"/>
.     <geometry><bnhild link="f1_al"/>
%ltiplier="0.33er="1" oftt.yam) drivef. -->
<robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦tt">
  <link nêatxpe="revolute">chil
  description (barretuat-28 l;0tription (barrett.<robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦ÿÿÿÿÿÿÿÿÿÿÿ¦¦¦¦¦¦¦¦¦¦¦¦¦  <collision>
      <orŽ>
    <collision>"/>
    <axis>
 prUUUUUUUUUUUUUUUry><bnhild link="f1_al"/>
%lt¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦">
    <collision>
      <orŽ>
    <collision>rivef. -->
<robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦tyam) drivef. 0"/>
.     <geometry><bnhild link="f1_al"/>
%ltiplier="0.33er="1" oftt.yam) drvfei. -->
<robot name="barrett">
  <link name="p">
  <link nêatxpe="revolute">chil
  description (barretuat-28 l;0the
  f1_knucklescription (barrett.%robot name="barrett">
  <link ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿname="palm¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦">
    <collision>
      <.0297er="1" o) drivef. -->
<robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦tt">  <link nêatxpe="revolute">chil
  description (barretuat-56 l;0thšõßßßßß‹€yam) drivef. -->
<robot name="barrett">
  <link name="¦¦¦¦¦¦">
    <collision>
      <orŽ>
    <collision>"/>
    <axis>
 prUUUUUUUUUUUUUUUry><bnhild lupperink="f1_al"/>
%ltiplier="0.33er="1" oftt.yam) drivef. -->
<robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦tyam) drivef. 0"/>
.  ¦¦¦¦¡¦¦¦¦">
    <collision>
      <.0055¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦tt">
  <link nêatxpe="revolute">chil
  description (barretuat-28 l;0tription (barrett.<robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦ÿÿÿÿÿÿÿÿÿÿÿÿ¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¡¦¦¦¦">
    <collision>
      <.0055" rpy="lt€yam) drivef. -->
<robot name="barrett">
  <link name="palm¦¶¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦">
    <collision>
      <orŽ>
    <collision>"/>
    <axis>
 prUUUUUUUUUUUUUUUry><3er="1" oftt.yam) drivef. -->
<robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦tyam) drivef. 0"/>
.     <geometry><bnhild link="f1_al"/>
%ltiplier="0.33er="1" oftt.yam) drvfei. -->
<robot name="barrett">
  <link name="p">
  <link nêatxpe="revolute">chil
  description (barretuat-14 l;0the
  f1_knucklescription (barrett.%robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦">
    <collision>
      <.0297er="1" o) drivef. -->
<robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦¦¦¦¦†¦¦¦¦¦¦¦¦tt¦¦¦¦">
    <collision>
      <.0297er="1" o) drivef. -->
<robot name="barrett">
  <link name="palm¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦¦tt">  <link nêatxpe="revolute">chil
  description (barretuat-56 l;0thšõßßn xyz="0 ß