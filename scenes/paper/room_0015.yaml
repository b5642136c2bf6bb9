format: pipetool/scene-1
name: room_0015
cell: 0.1
room: [5.3, 7.4, 3.9]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.9]
- kind: column
  min: [0.0, 6.8, 0.0]
  max: [0.6, 7.4, 3.9]
- kind: column
  min: [0.0, 3.6, 0.0]
  max: [0.6, 4.2, 3.9]
- kind: column
  min: [4.7, 0.0, 0.0]
  max: [5.3, 0.6, 3.9]
- kind: column
  min: [4.7, 6.8, 0.0]
  max: [5.3, 7.4, 3.9]
- kind: column
  min: [4.7, 3.6, 0.0]
  max: [5.3, 4.2, 3.9]
- kind: beam
  min: [0.0, 0.0, 3.3]
  max: [5.3, 0.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 7.0, 3.3]
  max: [5.3, 7.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.3]
  max: [0.4, 7.4, 3.9]
  role: main
- kind: beam
  min: [4.9, 0.0, 3.3]
  max: [5.3, 7.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 3.7, 3.3]
  max: [5.3, 4.1, 3.9]
  role: main
- kind: beam
  min: [0.0, 3.2, 3.5]
  max: [5.3, 3.4, 3.9]
  role: secondary
- kind: beam
  min: [0.0, 5.4, 3.5]
  max: [5.3, 5.6, 3.9]
  role: secondary
pipes:
- id: p1
  start: [5.3, 5.55, 1.55]
  end: [4.35, 7.4, 1.15]
  diameter: 0.1
