format: pipetool/scene-1
name: room_0047
cell: 0.1
room: [6.3, 6.1, 3.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.8]
- kind: column
  min: [0.0, 5.7, 0.0]
  max: [0.4, 6.1, 3.8]
- kind: column
  min: [5.9, 0.0, 0.0]
  max: [6.3, 0.4, 3.8]
- kind: column
  min: [5.9, 5.7, 0.0]
  max: [6.3, 6.1, 3.8]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [6.3, 0.4, 3.8]
  role: main
- kind: beam
  min: [0.0, 5.7, 3.2]
  max: [6.3, 6.1, 3.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.4, 6.1, 3.8]
  role: main
- kind: beam
  min: [5.9, 0.0, 3.2]
  max: [6.3, 6.1, 3.8]
  role: main
- kind: beam
  min: [0.0, 2.8, 3.5]
  max: [6.3, 3.0, 3.8]
  role: secondary
pipes:
- id: p1
  start: [5.55, 6.1, 3.15]
  end: [6.3, 1.05, 1.15]
  diameter: 0.1
